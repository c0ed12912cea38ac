//! `hydro example`: complete vessel files to start from (the same as in vessels/).

use super::Outcome;
use clap::Args;

#[derive(Args)]
pub struct ExampleArgs {
    /// Name of the example (see --list)
    #[arg(required_unless_present = "list")]
    pub name: Option<String>,
    /// List the examples
    #[arg(long)]
    pub list: bool,
}

/// Self-contained examples; the WAMIT vessels (tanker, semisub) need their data
/// files beside them and are shipped in vessels/ instead.
const EXAMPLES: [(&str, &str, &str); 5] = [
    (
        "box-barge",
        "box barge 100 x 20 x 5 m with one slack tank",
        include_str!("../../vessels/box-barge.toml"),
    ),
    (
        "ship",
        "ship given by form coefficients (Lpp 92 m, C_b 0.75, C_w 0.85)",
        include_str!("../../vessels/ship.toml"),
    ),
    (
        "semisub-ballast",
        "semi-submersible of Example 4.3 with four ballast tanks",
        include_str!("../../vessels/semisub-ballast.toml"),
    ),
    (
        "rov",
        "neutrally buoyant underwater vehicle",
        include_str!("../../vessels/rov.toml"),
    ),
    (
        "asymmetric",
        "barge with an asymmetric waterplane outline and a crane load",
        include_str!("../../vessels/asymmetric.toml"),
    ),
];

/// The text of an example, by name.
pub fn example_text(name: &str) -> Option<&'static str> {
    EXAMPLES.iter().find(|e| e.0 == name).map(|e| e.2)
}

pub fn run(args: ExampleArgs) -> anyhow::Result<Outcome> {
    if args.list {
        let width = EXAMPLES.iter().map(|e| e.0.len()).max().unwrap_or(0);
        let list: String = EXAMPLES
            .iter()
            .map(|(name, about, _)| format!("{name:<width$}  {about}\n"))
            .collect();
        super::print_text(&list)?;
        return Ok(Outcome::Done);
    }
    let name = args.name.unwrap_or_default();
    let text = example_text(&name).ok_or_else(|| {
        let names: Vec<&str> = EXAMPLES.iter().map(|e| e.0).collect();
        anyhow::anyhow!(
            "unknown example '{name}': expected one of {}",
            names.join(", ")
        )
    })?;
    super::print_text(text)?;
    Ok(Outcome::Done)
}
