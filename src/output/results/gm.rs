//! `hydro gm`'s result: the metacentric heights, their free-surface and
//! suspended-load corrections, and the GM criteria (reference §4).
//!
//! The shipped box barge: GM_L = KB + BM_L − KG with BM_L = L²/(12 T), and the
//! criteria judged against the minima given:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::gm::GmOutput;
//! use hydro::physics::hydrostatics::stability::stability;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/box-barge.toml"))).unwrap();
//! let v = &loaded.vessel;
//! let s = stability(v).unwrap();
//! let p = v.particulars.unwrap();
//! let kb = p.draft / 2.0;
//! let kg = p.draft - v.centre_of_gravity.z;
//! let gm_l = kb + p.length * p.length / (12.0 * p.draft) - kg;
//! assert!((s.heights.gm_l - gm_l).abs() < 1e-9 * gm_l);
//! let json = serde_json::to_value(GmOutput::new(&v.name, &s, 0.15, Some(1.0))).unwrap();
//! assert_eq!(json["GM_L_m"], s.heights.gm_l);
//! ```

use crate::output::Table;
use crate::output::results::CommandOutput;
use crate::physics::hydrostatics::stability::Stability;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro gm` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct GmOutput {
    pub vessel: String,
    /// BM, KM and GM from the rectangular L × B bound of the waterplane.
    pub upper_bound: bool,
    /// The CSV's one row.
    #[serde(flatten)]
    pub summary: GmSummary,
    pub tanks: Vec<TankFsc>,
    pub loads: Vec<LoadLoss>,
}

/// The heights (m, above the keel; `None` where the file gives GM alone),
/// the corrections and the criteria.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GmSummary {
    #[serde(rename = "KB_m")]
    pub kb_m: Option<f64>,
    #[serde(rename = "KG_m")]
    pub kg_m: Option<f64>,
    #[serde(rename = "BM_T_m")]
    pub bm_t_m: Option<f64>,
    #[serde(rename = "BM_L_m")]
    pub bm_l_m: Option<f64>,
    #[serde(rename = "KM_T_m")]
    pub km_t_m: Option<f64>,
    #[serde(rename = "KM_L_m")]
    pub km_l_m: Option<f64>,
    #[serde(rename = "GM_T_m")]
    pub gm_t_m: f64,
    #[serde(rename = "GM_L_m")]
    pub gm_l_m: f64,
    #[serde(rename = "FSC_T_m")]
    pub fsc_t_m: f64,
    #[serde(rename = "FSC_L_m")]
    pub fsc_l_m: f64,
    pub load_loss_m: f64,
    #[serde(rename = "GM_T_eff_m")]
    pub gm_t_eff_m: f64,
    #[serde(rename = "GM_L_eff_m")]
    pub gm_l_eff_m: f64,
    #[serde(rename = "GM_T_min_m")]
    pub gm_t_min_m: f64,
    /// `None` when GM_L is not judged (no minimum asked for).
    #[serde(rename = "GM_L_min_m")]
    pub gm_l_min_m: Option<f64>,
    #[serde(rename = "pass_T")]
    pub pass_t: bool,
    #[serde(rename = "pass_L")]
    pub pass_l: Option<bool>,
    pub pass: bool,
}

/// One slack tank's free-surface correction (m).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TankFsc {
    pub tank: String,
    #[serde(rename = "FSC_T_m")]
    pub fsc_t_m: f64,
    #[serde(rename = "FSC_L_m")]
    pub fsc_l_m: f64,
}

/// One suspended load's loss of GM, h m_p / m (m).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct LoadLoss {
    pub load: String,
    pub loss_m: f64,
}

impl GmOutput {
    /// The result for vessel `name` of stability `s`, judged against the
    /// smallest effective GM_T accepted and, when asked, GM_L (m): each
    /// criterion passes at or above its minimum.
    pub fn new(name: &str, s: &Stability, gm_t_min: f64, gm_l_min: Option<f64>) -> GmOutput {
        let h = &s.heights;
        let (pass_t, pass_l) = (s.gm_t_eff >= gm_t_min, gm_l_min.map(|m| s.gm_l_eff >= m));
        GmOutput {
            vessel: name.to_string(),
            upper_bound: h.is_upper_bound,
            summary: GmSummary {
                kb_m: h.kb,
                kg_m: h.kg,
                bm_t_m: h.bm_t,
                bm_l_m: h.bm_l,
                km_t_m: h.km_t,
                km_l_m: h.km_l,
                gm_t_m: h.gm_t,
                gm_l_m: h.gm_l,
                fsc_t_m: s.fsc_t,
                fsc_l_m: s.fsc_l,
                load_loss_m: s.load_loss,
                gm_t_eff_m: s.gm_t_eff,
                gm_l_eff_m: s.gm_l_eff,
                gm_t_min_m: gm_t_min,
                gm_l_min_m: gm_l_min,
                pass_t,
                pass_l,
                pass: pass_t && pass_l != Some(false),
            },
            tanks: s
                .tanks
                .iter()
                .map(|t| TankFsc {
                    tank: t.name.clone(),
                    fsc_t_m: t.transverse,
                    fsc_l_m: t.longitudinal,
                })
                .collect(),
            loads: s
                .loads
                .iter()
                .map(|l| LoadLoss {
                    load: l.name.clone(),
                    loss_m: l.loss,
                })
                .collect(),
        }
    }
}

impl CommandOutput for GmOutput {
    /// The tables: the heights, the tanks' and loads' corrections (when
    /// there are any) and the criteria.
    fn tables(&self) -> Vec<Table> {
        let s = &self.summary;
        let bound = if self.upper_bound {
            " (upper bound)"
        } else {
            ""
        };
        let mut heights = Table::new(
            format!("{} — metacentric heights{bound}", self.vessel),
            &["quantity", "value_m"],
        );
        for (name, v) in [
            ("KB", s.kb_m),
            ("KG", s.kg_m),
            ("BM_T", s.bm_t_m),
            ("BM_L", s.bm_l_m),
            ("KM_T", s.km_t_m),
            ("KM_L", s.km_l_m),
            ("GM_T", Some(s.gm_t_m)),
            ("GM_L", Some(s.gm_l_m)),
            ("FSC_T", Some(s.fsc_t_m)),
            ("FSC_L", Some(s.fsc_l_m)),
            ("load_loss", Some(s.load_loss_m)),
            ("GM_T_eff", Some(s.gm_t_eff_m)),
            ("GM_L_eff", Some(s.gm_l_eff_m)),
        ] {
            heights.push(vec![name.into(), v.into()]);
        }
        let mut tables = vec![heights];
        if !self.tanks.is_empty() {
            tables.push(Table::of_rows(
                "free-surface correction per tank (empty and full tanks have none)",
                &self.tanks,
            ));
        }
        if !self.loads.is_empty() {
            tables.push(Table::of_rows(
                "loss of GM from suspended loads (h m_p / m)",
                &self.loads,
            ));
        }
        // The verdict words of every table (`stability`, `damage`).
        let verdict = |p: bool| if p { "pass" } else { "FAIL" };
        let mut criteria = Table::new("criteria", &["criterion", "value_m", "minimum_m", "result"]);
        let judged = [
            (
                "GM_T_eff >= GM_T_min",
                s.gm_t_eff_m,
                Some(s.gm_t_min_m),
                Some(s.pass_t),
            ),
            ("GM_L_eff >= GM_L_min", s.gm_l_eff_m, s.gm_l_min_m, s.pass_l),
        ];
        for (criterion, value, minimum, pass) in judged
            .into_iter()
            .filter_map(|(c, v, m, p)| Some((c, v, m?, p?)))
        {
            criteria.push(vec![
                criterion.into(),
                value.into(),
                minimum.into(),
                verdict(pass).into(),
            ]);
        }
        tables.push(criteria);
        tables
    }

    /// The CSV: the summary as one row.
    fn csv(&self) -> Option<Table> {
        Some(Table::of_rows("gm", std::slice::from_ref(&self.summary)))
    }
}
