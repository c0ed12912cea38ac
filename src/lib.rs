//! `hydro`: hydrostatics of marine craft after Fossen, *Guidance and Control of
//! Vehicles*, Chapter 4, and what its users need next (docs/architecture.md).
//!
//! Three layers, kept apart:
//! - [`physics`]: pure functions over plain data, one module per topic;
//! - [`input`] and [`output`]: readers that turn bytes into checked data and writers
//!   that turn reports into table, CSV or JSON text;
//! - [`ops`]: one request and result a command, over the layers above;
//! - the command line (`src/cmd/`, in the binary), one file per subcommand,
//!   and the Python package (`python/`): two fronts over [`ops`].
//!
//! From other Rust code: read a vessel, compute, and render the typed result
//! a command prints. A 100 × 20 m box barge at 5 m draught with KG = 6 m has
//! KB = T/2 = 2.5 m and BM_T = B²/(12T) = 6.667 m, so GM_T = 3.167 m:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel_text;
//! use hydro::output::results::{CommandOutput, gm::GmOutput};
//! use hydro::physics::hydrostatics::stability::stability;
//! use std::path::Path;
//!
//! let text = r#"
//! name = "Box barge"
//! kind = "surface"
//! [particulars]
//! lpp = 100.0
//! beam = 20.0
//! draft = 5.0
//! volume = 10000.0
//! [gravity]
//! kg = 6.0
//! [buoyancy]
//! kb = 2.5
//! [waterplane]
//! half = true
//! outline = [[-50.0, 0.0], [-50.0, 10.0], [50.0, 10.0], [50.0, 0.0]]
//! "#;
//! let loaded = load_vessel_text(Path::new("barge.toml"), text).unwrap();
//! let s = stability(&loaded.vessel).unwrap();
//! assert!((s.heights.gm_t - (2.5 + 400.0 / 60.0 - 6.0)).abs() < 1e-9);
//! let output = GmOutput::new(&loaded.vessel.name, &s, 0.15, None);
//! let json = serde_json::to_value(&output).unwrap();
//! assert_eq!(json["GM_T_m"], s.heights.gm_t);
//! assert_eq!(output.tables()[0].columns, ["quantity", "value_m"]);
//! ```

pub mod input;
pub mod ops;
pub mod output;
pub mod physics;
