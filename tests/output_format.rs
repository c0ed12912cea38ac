//! Every command's JSON against docs/output-format.md: the keys, their order,
//! and nothing undocumented (issue 12). The document's `keys` blocks are parsed
//! here; each is checked on one or more runs of its command.

mod common;

use serde_json::Value;

/// One documented key: a name (maybe a `<…>` pattern), optional or not, and
/// what its value holds.
#[derive(Debug)]
struct Key {
    name: String,
    optional: bool,
    shape: Shape,
}

#[derive(Debug)]
enum Shape {
    Plain,
    Object(Vec<Key>),
    Objects(Vec<Key>),
    List,
}

fn parse(chars: &[char], at: &mut usize) -> Vec<Key> {
    let mut keys = Vec::new();
    loop {
        while *at < chars.len() && chars[*at].is_whitespace() {
            *at += 1;
        }
        if *at >= chars.len() || chars[*at] == '}' || chars[*at] == ']' {
            return keys;
        }
        let start = *at;
        while *at < chars.len() && !"{}[]? \n".contains(chars[*at]) {
            *at += 1;
        }
        let name: String = chars[start..*at].iter().collect();
        let shape = match chars.get(*at) {
            Some('{') => {
                *at += 1;
                let inner = parse(chars, at);
                assert_eq!(chars[*at], '}');
                *at += 1;
                Shape::Object(inner)
            }
            Some('[') => {
                *at += 1;
                let inner = parse(chars, at);
                assert_eq!(chars[*at], ']');
                *at += 1;
                if inner.is_empty() {
                    Shape::List
                } else {
                    Shape::Objects(inner)
                }
            }
            _ => Shape::Plain,
        };
        let optional = chars.get(*at) == Some(&'?');
        if optional {
            *at += 1;
        }
        keys.push(Key {
            name,
            optional,
            shape,
        });
    }
}

fn matches(pattern: &str, key: &str) -> bool {
    match (pattern.find('<'), pattern.find('>')) {
        (Some(a), Some(b)) => {
            let (prefix, suffix) = (&pattern[..a], &pattern[b + 1..]);
            key.len() > prefix.len() + suffix.len()
                && key.starts_with(prefix)
                && key.ends_with(suffix)
        }
        _ => pattern == key,
    }
}

fn check(value: &Value, keys: &[Key], path: &str) {
    let object = value
        .as_object()
        .unwrap_or_else(|| panic!("{path}: expected an object, got {value}"));
    let actual: Vec<(&String, &Value)> = object.iter().collect();
    let mut i = 0;
    for (k, key) in keys.iter().enumerate() {
        let is_pattern = key.name.contains('<');
        // A pattern takes keys up to the next documented one.
        let next = keys.get(k + 1).map(|n| n.name.as_str());
        let mut seen = 0;
        while i < actual.len()
            && matches(&key.name, actual[i].0)
            && !(is_pattern && next.is_some_and(|n| matches(n, actual[i].0)))
        {
            let here = format!("{path}.{}", actual[i].0);
            match &key.shape {
                Shape::Plain => assert!(
                    !actual[i].1.is_object() && !actual[i].1.is_array(),
                    "{here}: expected a number, string, bool or null"
                ),
                Shape::List => {
                    let a = actual[i]
                        .1
                        .as_array()
                        .unwrap_or_else(|| panic!("{here}: expected an array"));
                    assert!(
                        a.iter().all(|x| !x.is_object()),
                        "{here}: expected no objects"
                    );
                }
                Shape::Object(inner) => {
                    // A decoupled mode without a solution is {"error": …}.
                    if actual[i].1.get("error").is_none() {
                        check(actual[i].1, inner, &here)
                    }
                }
                Shape::Objects(inner) => {
                    let a = actual[i]
                        .1
                        .as_array()
                        .unwrap_or_else(|| panic!("{here}: expected an array"));
                    for (k, x) in a.iter().enumerate() {
                        check(x, inner, &format!("{here}[{k}]"));
                    }
                }
            }
            i += 1;
            seen += 1;
            if !is_pattern {
                break;
            }
        }
        assert!(
            seen > 0 || key.optional,
            "{path}: missing key {} (next actual: {:?})",
            key.name,
            actual.get(i).map(|a| a.0)
        );
    }
    assert!(
        i == actual.len(),
        "{path}: undocumented or out-of-order key {}",
        actual[i].0
    );
}

fn documented() -> Vec<(String, Vec<Key>)> {
    let text = std::fs::read_to_string("docs/output-format.md").unwrap();
    text.split("```keys ")
        .skip(1)
        .map(|block| {
            let (name, rest) = block.split_once('\n').unwrap();
            let body = rest.split("```").next().unwrap();
            let chars: Vec<char> = body.chars().collect();
            let mut at = 0;
            let keys = parse(&chars, &mut at);
            assert_eq!(at, chars.len(), "{name}: unparsed text");
            (name.trim().to_string(), keys)
        })
        .collect()
}

/// The `keys` blocks are generated from the typed results' schemas
/// (`hydro::output::results::key_line`): a block that differs from its type
/// is stale and fails here; `HYDRO_WRITE_DOCS=1 cargo test --test
/// output_format` rewrites them (issue 21).
#[test]
fn the_documents_keys_are_generated_from_the_types() {
    use hydro::output::results::{TYPED_COMMANDS, key_line, schema_of};
    let path = "docs/output-format.md";
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = String::new();
    let mut rest = text.as_str();
    let mut named = vec![];
    while let Some(at) = rest.find("```keys ") {
        let (before, block) = rest.split_at(at);
        out += before;
        let header_end = block.find('\n').unwrap();
        let name = block["```keys ".len()..header_end].trim().to_string();
        let body_end = header_end + block[header_end..].find("```").unwrap();
        let schema =
            schema_of(&name).unwrap_or_else(|| panic!("block {name}: no such typed command"));
        let generated = key_line(&schema);
        if std::env::var_os("HYDRO_WRITE_DOCS").is_none() {
            assert_eq!(
                block[header_end..body_end].trim(),
                generated,
                "{path}: block {name} is stale (HYDRO_WRITE_DOCS=1 rewrites it)"
            );
        }
        out += &format!("```keys {name}\n{generated}\n");
        rest = &block[body_end..];
        named.push(name);
    }
    out += rest;
    for command in TYPED_COMMANDS {
        assert!(
            named.iter().any(|n| n == command),
            "{path}: no block for {command}"
        );
    }
    if std::env::var_os("HYDRO_WRITE_DOCS").is_some() {
        std::fs::write(path, out).unwrap();
    }
}

#[test]
fn every_commands_json_is_as_documented() {
    let runs: &[(&str, &[&str])] = &[
        ("restoring", &["restoring", "vessels/ship.toml"]),
        (
            "restoring",
            &[
                "restoring",
                "vessels/box-barge.toml",
                "--phi",
                "2",
                "--about",
                "cf",
            ],
        ),
        ("gm", &["gm", "vessels/box-barge.toml"]),
        ("gm", &["gm", "vessels/asymmetric.toml"]),
        ("gm", &["gm", "vessels/tanker.toml"]),
        ("periods", &["periods", "vessels/tanker.toml"]),
        ("periods", &["periods", "vessels/rov.toml"]),
        (
            "periods",
            &["periods", "vessels/barge-drafts.toml", "--draft", "2.5"],
        ),
        (
            "periods-sweep",
            &["periods", "vessels/semisub.toml", "--sweep", "gm_t=1:1:3"],
        ),
        (
            "periods-sweep",
            &["periods", "vessels/tanker.toml", "--sweep", "r44=15:1:16"],
        ),
        (
            "periods-sweep",
            &[
                "periods",
                "vessels/box-barge.toml",
                "--sweep",
                "mass=8000t:2000t:12000t",
            ],
        ),
        (
            "periods-sweep",
            &[
                "periods",
                "vessels/barge-drafts.toml",
                "--sweep",
                "draft=2:0.5:4",
            ],
        ),
        (
            "response",
            &["response", "vessels/tanker.toml", "--dof", "roll"],
        ),
        ("rao", &["rao", "vessels/tanker.toml", "--heading", "180"]),
        (
            "spectrum",
            &["spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10"],
        ),
        (
            "motions",
            &[
                "motions",
                "vessels/tanker.toml",
                "--type",
                "pm",
                "--wind",
                "15",
                "--heading",
                "180",
                "--point",
                "bow=150,0,-20",
            ],
        ),
        (
            "simulate",
            &[
                "simulate",
                "vessels/box-barge.toml",
                "--phi",
                "10",
                "--duration",
                "30",
            ],
        ),
        ("trim", &["trim", "--z", "0", "--phi", "2", "--theta", "0"]),
        (
            "trim",
            &["trim", "--z", "-3", "--phi", "10", "--theta", "5"],
        ),
        (
            "pretrim",
            &[
                "pretrim",
                "--scenario",
                "vessels/scenarios/rocket-transfer.toml",
            ],
        ),
        ("hull", &["hull", "vessels/mss/tanker/tanker.gdf"]),
        (
            "hull",
            &[
                "hull",
                "vessels/meshes/box-barge.gdf",
                "--mass",
                "2.0e6",
                "--cg",
                "0,0,0",
                "--equilibrium",
            ],
        ),
        ("hull", &["hull", "vessels/tanker-mesh.toml"]),
        (
            "hull",
            &["hull", "vessels/meshes/coaster.gdf", "--phi", "3"],
        ),
        (
            "hull-drafts",
            &["hull", "vessels/meshes/box-barge.gdf", "--drafts", "1:1:4"],
        ),
        (
            "tanks",
            &["tanks", "vessels/tank-shapes.toml", "--heel", "10"],
        ),
        (
            "stability",
            &["stability", "vessels/coaster-stability.toml"],
        ),
        (
            "stability",
            &["stability", "vessels/box-barge-stability.toml"],
        ),
        ("damage", &["damage", "vessels/barge-damage.toml"]),
        ("strength", &["strength", "vessels/barge-strength.toml"]),
        (
            "cross-curves",
            &[
                "cross-curves",
                "vessels/coaster-stability.toml",
                "--displacements",
                "2000t,3000t",
            ],
        ),
        (
            "operability",
            &[
                "operability",
                "vessels/tanker.toml",
                "--scatter",
                "vessels/scatter-synthetic.csv",
                "--limit",
                "roll=4deg",
            ],
        ),
        (
            "export",
            &[
                "export",
                "vessels/tanker.toml",
                "--to",
                "wamit",
                "--out",
                "<dir>/t",
            ],
        ),
        (
            "bem",
            &[
                "bem",
                "vessels/sphere.toml",
                "--omegas",
                "1",
                "--headings",
                "180",
                "--out",
                "<dir>/s",
            ],
        ),
    ];
    let docs = documented();
    let dir = tempfile::tempdir().unwrap();
    for (name, _) in &docs {
        assert!(
            runs.iter().any(|r| r.0 == name),
            "block {name} is never checked"
        );
    }
    for (name, args) in runs {
        let keys = &docs
            .iter()
            .find(|d| &d.0 == name)
            .unwrap_or_else(|| panic!("no block {name}"))
            .1;
        let mut args: Vec<String> = args
            .iter()
            .map(|a| a.replace("<dir>", dir.path().to_str().unwrap()))
            .collect();
        args.extend(["--format".into(), "json".into(), "-q".into()]);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, json, err) = common::hydro_run(&refs);
        assert!(matches!(code, Some(0) | Some(1)), "{args:?}: {err}");
        assert_eq!(json["hydro_version"], env!("CARGO_PKG_VERSION"));
        assert_eq!(json["schema_version"], hydro::output::SCHEMA_VERSION);
        check(&json, keys, &format!("{name} {args:?}"));
    }
}

#[test]
fn json_keys_are_the_csv_columns_where_both_are_tables() {
    // gm's one CSV row and its JSON name each value alike, in the same order.
    let out = assert_cmd::Command::cargo_bin("hydro")
        .unwrap()
        .args(["gm", "vessels/box-barge.toml", "--format", "csv"])
        .output()
        .unwrap();
    let header = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    let (_, json, _) = common::hydro_run(&["gm", "vessels/box-barge.toml", "--format", "json"]);
    let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
    let columns: Vec<&str> = header.split(',').collect();
    let start = keys.iter().position(|k| *k == columns[0]).unwrap();
    assert_eq!(
        keys[start..start + columns.len()]
            .iter()
            .map(|k| k.as_str())
            .collect::<Vec<_>>(),
        columns
    );
}

#[test]
fn round_off_prints_as_zero() {
    // The tanker's mesh is symmetric to 1e-14 in places: no −0 and no e-14
    // noise in any format.
    for format in ["table", "csv", "json"] {
        let (code, _, _) =
            common::hydro_run(&["hull", "vessels/meshes/box-barge.gdf", "--format", format]);
        assert_eq!(code, Some(0));
        let out = assert_cmd::Command::cargo_bin("hydro")
            .unwrap()
            .args([
                "hull",
                "vessels/meshes/box-barge.gdf",
                "--mass",
                "2.0e6",
                "--cg",
                "0,0,0",
                "--equilibrium",
                "--format",
                format,
            ])
            .output()
            .unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            !text.contains("-0.0") && !text.contains("-0,") && !text.contains("e-1"),
            "{format}: {text}"
        );
    }
}
