//! Every `--plot` (issue 12), checked as a picture would be: an SVG with the
//! title, a legend entry for every line, tick labels without needless zeros,
//! every text inside the canvas (estimated at 0.6 em a character), no NaN; the
//! colours are Okabe–Ito's. (The figures were also rendered to PNG and looked
//! at; see the README.)

mod common;

struct Svg {
    width: f64,
    texts: Vec<(f64, String, String, f64, bool)>,
    raw: String,
}

fn attribute(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    Some(tag[start..].split('"').next()?.to_string())
}

fn read_svg(path: &std::path::Path) -> Svg {
    let raw = std::fs::read_to_string(path).unwrap();
    assert!(
        raw.starts_with("<svg") && raw.trim_end().ends_with("</svg>"),
        "not an SVG"
    );
    let head = raw.split('>').next().unwrap();
    // Coordinates are in the viewBox's units (the drawing may be finer than
    // the canvas it is shown on).
    let width: f64 = match attribute(head, "viewBox") {
        Some(b) => b.split(' ').nth(2).unwrap().parse().unwrap(),
        None => attribute(head, "width").unwrap().parse().unwrap(),
    };
    let mut texts = Vec::new();
    for piece in raw.split("<text").skip(1) {
        let (tag, rest) = piece.split_once('>').unwrap();
        let content = rest.split("</text>").next().unwrap().trim().to_string();
        let x: f64 = attribute(tag, "x").unwrap().parse().unwrap();
        let size: f64 = attribute(tag, "font-size")
            .unwrap_or("12".into())
            .parse()
            .unwrap();
        let anchor = attribute(tag, "text-anchor").unwrap_or("start".into());
        let rotated = tag.contains("rotate(");
        texts.push((x, anchor, content, size, rotated));
    }
    Svg { width, texts, raw }
}

fn check(svg: &Svg, what: &str, labels: &[&str]) {
    assert!(!svg.raw.contains("NaN"), "{what}: NaN in the SVG");
    for label in labels {
        assert!(
            svg.texts.iter().any(|t| t.2.contains(label)),
            "{what}: no text '{label}'"
        );
    }
    for (x, anchor, content, size, rotated) in &svg.texts {
        if *rotated {
            continue;
        }
        let w = 0.6 * size * content.chars().count() as f64;
        let (lo, hi) = match anchor.as_str() {
            "middle" => (x - w / 2.0, x + w / 2.0),
            "end" => (x - w, *x),
            _ => (*x, x + w),
        };
        assert!(
            lo >= -1.0 && hi <= svg.width + 1.0,
            "{what}: '{content}' at {x} runs off the canvas"
        );
        // Tick labels: numbers without a needless trailing ".0".
        if content.parse::<f64>().is_ok() {
            assert!(
                !content.ends_with(".0") && content != "-0",
                "{what}: tick '{content}'"
            );
        }
    }
    // Every line colour is Okabe–Ito's or a grey (axes, grid, bands).
    let palette = [
        "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
    ];
    assert!(svg.raw.contains(palette[0]), "{what}: no Okabe–Ito line");
    for piece in svg.raw.split("stroke=\"#").skip(1) {
        let colour = format!("#{}", &piece[..6]);
        let grey = colour[1..3] == colour[3..5] && colour[3..5] == colour[5..7];
        assert!(
            palette.contains(&colour.as_str()) || grey,
            "{what}: colour {colour}"
        );
    }
}

#[test]
fn every_plot_is_a_readable_picture() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &[
                "pretrim",
                "--scenario",
                "vessels/scenarios/rocket-transfer.toml",
            ],
            &[
                "automatic pretrimming",
                "roll φ",
                "pitch θ",
                "φ setpoint",
                "settling band",
                "aft-port",
                "fore-starboard",
                "p1",
                "p3 (on p1)",
                "starts moving",
                "volume (m³)",
                "flow (m³/s)",
            ],
        ),
        (
            &[
                "periods",
                "vessels/barge-drafts.toml",
                "--sweep",
                "draft=2:0.25:4",
            ],
            &[
                "against draught",
                "heave, decoupled",
                "pitch, coupled",
                "draught T (m)",
                "natural period T (s)",
            ],
        ),
        (
            &["periods", "vessels/semisub.toml", "--sweep", "gm_t=2:1:8"],
            &["GM_T (m)", "roll, coupled"],
        ),
        (
            &["response", "vessels/tanker.toml", "--dof", "roll"],
            &["forced roll", "amplitude ratio", "phase lag", "ω/ω₀"],
        ),
        (
            &["rao", "vessels/tanker.toml", "--heading", "90,180"],
            &[
                "motion RAOs",
                "β = 90°",
                "β = 180°",
                "roll (°/m)",
                "heave phase (°)",
                "wave period T (s)",
            ],
        ),
        (
            &["spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10"],
            &[
                "wave spectrum: JONSWAP",
                "S(ω) (m²·s/rad)",
                "wave frequency ω (rad/s)",
            ],
        ),
        (
            &[
                "motions",
                "vessels/tanker.toml",
                "--type",
                "pm",
                "--wind",
                "15",
                "--heading",
                "130",
            ],
            &[
                "heading 130°",
                "waves",
                "translations (m²·s/rad)",
                "rotations (deg²·s/rad)",
                "roll",
            ],
        ),
        (
            &["simulate", "vessels/tanker.toml", "--z", "1", "--phi", "5"],
            &["free decay", "heave z", "roll φ", "pitch θ", "t (s)"],
        ),
        (
            &["stability", "vessels/coaster-stability.toml"],
            &[
                "GZ at free trim",
                "heel φ (°)",
                "GZ max",
                "deck edge",
                "flooding",
                "area b",
                "θ0",
            ],
        ),
        (
            &["hull", "vessels/meshes/coaster.gdf", "--drafts", "1:0.5:6"],
            &[
                "hydrostatic table",
                "displacement Δ",
                "KM_T",
                "LCF",
                "MCT 1 cm (t·m)",
                "TPC (t/cm)",
                "waterplane area (m²)",
                "draught T (m)",
            ],
        ),
    ];
    for (args, labels) in cases {
        let path = dir.path().join(format!("{}.svg", args[0]));
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["--plot", path.to_str().unwrap(), "-q"]);
        let (code, _, err) = common::hydro_run(&all);
        assert!(matches!(code, Some(0) | Some(1)), "{args:?}: {err}");
        check(&read_svg(&path), &format!("{args:?}"), labels);
    }
}

#[test]
fn plot_options_are_refused_where_there_is_no_curve() {
    for args in [
        &["periods", "vessels/tanker.toml", "--plot", "x.svg"][..],
        &["hull", "vessels/meshes/coaster.gdf", "--plot", "x.svg"][..],
        // Every heading of the tanker: 36 lines a panel.
        &["rao", "vessels/tanker.toml", "--plot", "x.svg"][..],
        &[
            "response",
            "vessels/tanker.toml",
            "--dof",
            "roll",
            "--plot",
            "x.png",
        ][..],
    ] {
        let (code, _, err) = common::hydro_run(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains("--plot"), "{err}");
    }
}
