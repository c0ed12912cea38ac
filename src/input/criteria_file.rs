//! A criteria file (TOML or JSON; docs/criteria.md): `[[rule]]`s that each
//! choose a built-in rule set (`use = "IS 2.2"`, …) or state a rule of their
//! own (`kind = "area"`, …), read into the [`Criterion`]s the analyses judge
//! and the damage regulations `hydro damage` applies.
//!
//! ```
//! use hydro::input::criteria_file::parse_criteria;
//! use std::path::Path;
//!
//! let text = r#"
//! name = "coaster, with a crane"
//! [[rule]]
//! use = "IS 2.2"
//! [[rule]]
//! kind = "heel"
//! heeling = "crane"
//! mass = 20.0e3
//! outreach = 14.0
//! at_most = 5.0
//! "#;
//! let set = parse_criteria(Path::new("c.toml"), text).unwrap();
//! assert_eq!(set.intact.len(), 7);
//! // An unknown rule names the field and the nearest name.
//! let bad = parse_criteria(Path::new("c.toml"), "[[rule]]\nuse = \"IS 2.22\"\n").unwrap_err();
//! assert!(bad.to_string().contains("rule[0].use"), "{bad}");
//! assert!(bad.to_string().contains("did you mean 'IS 2.2'"), "{bad}");
//! ```

use crate::input::{InputError, nearest_name, read_document_text};
use crate::physics::loading::damage::DamageRules;
use crate::physics::loading::large_angle::criteria::Bound;
use crate::physics::loading::large_angle::rules::{
    Criterion, Heeling, Measure, is_code_2_2, is_code_2_3, is_code_3_1_crowding,
    is_code_3_1_turning,
};
use schemars::JsonSchema;
use serde::Deserialize;
use std::path::Path;

/// A criteria file.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CriteriaFile {
    /// The JSON Schema the file follows (`hydro schema criteria`), for
    /// editors; not read otherwise.
    #[serde(rename = "$schema")]
    pub schema: Option<String>,
    /// The rule set's name, shown as the criteria table's title.
    pub name: Option<String>,
    /// The rules, in the order the reports list them.
    #[serde(default)]
    pub rule: Vec<RuleSection>,
}

/// One `[[rule]]`: a built-in set by `use`, or a rule by `kind`.
#[derive(Debug, Deserialize, Clone, Default, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RuleSection {
    /// A built-in set: `IS 2.2`, `IS 2.3`, `IS 3.1 crowding` (with `moment`,
    /// or `passengers`, `lever` and `passenger_mass`), `IS 3.1 turning`
    /// (with `speed`), `MARPOL 28(6)`, `SOLAS 7-2`.
    #[serde(rename = "use")]
    pub builtin: Option<String>,
    /// A rule of its own: `area`, `gz-at`, `gz-max`, `angle-of-gz-max`,
    /// `range`, `gm`, `heel`.
    pub kind: Option<String>,
    /// Its id and text in the reports (default `rule[k]` and a text from its
    /// kind).
    pub id: Option<String>,
    pub text: Option<String>,
    /// The bound (m·rad for an area, m for a lever or GM, ° for an angle or
    /// range): one of the two.
    pub at_least: Option<f64>,
    pub at_most: Option<f64>,
    /// `area`: from and to (°), to no further than θ_f when `or_flooding`;
    /// `gz-max`: from (°, default 0).
    pub from: Option<f64>,
    pub to: Option<f64>,
    pub or_flooding: Option<bool>,
    /// `gz-at`: the angle (°).
    pub angle: Option<f64>,
    /// `heel`: what heels her: `moment`, `crowding`, `turning`, `crane`,
    /// `towing`, `wind` or `lever`.
    pub heeling: Option<String>,
    /// N·m (`moment`, `IS 3.1 crowding`).
    pub moment: Option<f64>,
    /// `crowding`: the number of passengers, each `passenger_mass` kg
    /// (default 75, the IS Code's mass a passenger), their centre `lever` m off the centreline.
    pub passengers: Option<f64>,
    pub passenger_mass: Option<f64>,
    /// m: the crowd's transverse shift (`crowding`), or the lever itself
    /// (`lever`, × cos φ unless `cosine = false`).
    pub lever: Option<f64>,
    pub cosine: Option<bool>,
    /// m/s: the service speed (`turning`, `IS 3.1 turning`).
    pub speed: Option<f64>,
    /// `crane`: the load (kg) and its outreach from the centreline (m).
    pub mass: Option<f64>,
    pub outreach: Option<f64>,
    /// `towing`: the tow line's transverse pull (N) and its height above the
    /// centre of lateral resistance (m); `wind`: that of the wind's area.
    pub force: Option<f64>,
    pub height: Option<f64>,
    /// `wind`: pressure (N/m²) on the lateral area (m²) at `height`.
    pub pressure: Option<f64>,
    pub area: Option<f64>,
    /// `heel`: also at most this share of the deck-edge immersion angle.
    pub deck_edge_fraction: Option<f64>,
}

/// A criteria file read and checked.
#[derive(Debug, Clone, PartialEq)]
pub struct CriteriaSet {
    pub path: std::path::PathBuf,
    pub name: String,
    /// For `hydro stability`.
    pub intact: Vec<Criterion>,
    /// For `hydro damage`.
    pub damage: DamageRules,
}

impl CriteriaSet {
    /// The intact criteria, for `hydro stability`; an error naming the
    /// file when it has none.
    pub fn intact_rules(&self) -> Result<&[Criterion], InputError> {
        if self.intact.is_empty() {
            return Err(InputError::new(
                &self.path,
                "rule: missing: no intact criteria for `hydro stability` (MARPOL 28(6) and SOLAS 7-2 are `hydro damage`'s)",
            ));
        }
        Ok(&self.intact)
    }

    /// The damage regulations, for `hydro damage`; an error naming the file
    /// when it chooses none.
    pub fn damage_rules(&self) -> Result<DamageRules, InputError> {
        if !(self.damage.marpol || self.damage.solas) {
            return Err(InputError::new(
                &self.path,
                "rule: missing: no damage criteria for `hydro damage`: use = \"MARPOL 28(6)\" or \"SOLAS 7-2\"",
            ));
        }
        Ok(self.damage)
    }
}

/// The built-in sets' names.
pub const BUILT_IN: [&str; 6] = [
    "IS 2.2",
    "IS 2.3",
    "IS 3.1 crowding",
    "IS 3.1 turning",
    "MARPOL 28(6)",
    "SOLAS 7-2",
];

/// The rule kinds' names.
pub const KINDS: [&str; 7] = [
    "area",
    "gz-at",
    "gz-max",
    "angle-of-gz-max",
    "range",
    "gm",
    "heel",
];

/// The heelings' names.
pub const HEELINGS: [&str; 7] = [
    "moment", "crowding", "turning", "crane", "towing", "wind", "lever",
];

/// The JSON Schema of a criteria file (`hydro schema criteria`).
pub fn json_schema() -> serde_json::Value {
    let mut schema = schemars::schema_for!(CriteriaFile);
    schema.insert("title".into(), "hydro criteria file".into());
    schema.insert(
        "description".into(),
        "Stability criteria for `hydro stability --criteria` and `hydro damage --criteria` (TOML or JSON): built-in sets by `use`, rules of its own by `kind`; angles in degrees. See docs/criteria.md.".into(),
    );
    schema.to_value()
}

/// Reads a criteria file.
pub fn read_criteria(path: &Path) -> Result<CriteriaSet, InputError> {
    parse_criteria(path, &read_document_text(path)?)
}

/// A criteria file's text as if read from `path`.
pub fn parse_criteria(path: &Path, text: &str) -> Result<CriteriaSet, InputError> {
    let file: CriteriaFile = crate::input::parse_document(path, text, "a criteria file")?;
    if file.rule.is_empty() {
        return Err(InputError::new(
            path,
            "rule: missing: a criteria file lists one [[rule]] or more",
        ));
    }
    let mut set = CriteriaSet {
        path: path.to_path_buf(),
        name: file
            .name
            .clone()
            .unwrap_or_else(|| path.display().to_string()),
        intact: Vec::new(),
        damage: DamageRules {
            marpol: false,
            solas: false,
        },
    };
    for (k, r) in file.rule.iter().enumerate() {
        let rule = RuleReader { path, k, r };
        match (&r.builtin, &r.kind) {
            (Some(_), Some(_)) => {
                return Err(rule.fail(
                    "kind",
                    "give `use` (a built-in set) or `kind` (a rule of its own), not both",
                ));
            }
            (None, None) => {
                return Err(rule.fail(
                    "kind",
                    "missing: `use` a built-in set or state a rule by `kind`",
                ));
            }
            (Some(name), None) => rule.built_in(name, &mut set)?,
            (None, Some(kind)) => set.intact.push(rule.own(kind)?),
        }
    }
    Ok(set)
}

/// One `[[rule]]` being read: the file, its index and its section.
struct RuleReader<'a> {
    path: &'a Path,
    k: usize,
    r: &'a RuleSection,
}

impl RuleReader<'_> {
    fn fail(&self, field: &str, message: impl std::fmt::Display) -> InputError {
        InputError::new(self.path, format!("rule[{}].{field}: {message}", self.k))
    }

    /// A name that is none of `known`: the error lists them and the
    /// nearest.
    fn unknown(&self, field: &str, what: &str, name: &str, known: &[&str]) -> InputError {
        let near = nearest_name(name, known)
            .map(|n| format!("; did you mean '{n}'?"))
            .unwrap_or_default();
        self.fail(
            field,
            format!(
                "unknown {what} '{name}': expected one of {}{near}",
                known.join(", ")
            ),
        )
    }

    /// The keys the section gives, by name.
    fn given(&self) -> Vec<&'static str> {
        let r = self.r;
        let keys: [(&str, bool); 21] = [
            ("id", r.id.is_some()),
            ("text", r.text.is_some()),
            ("at_least", r.at_least.is_some()),
            ("at_most", r.at_most.is_some()),
            ("from", r.from.is_some()),
            ("to", r.to.is_some()),
            ("or_flooding", r.or_flooding.is_some()),
            ("angle", r.angle.is_some()),
            ("heeling", r.heeling.is_some()),
            ("moment", r.moment.is_some()),
            ("passengers", r.passengers.is_some()),
            ("passenger_mass", r.passenger_mass.is_some()),
            ("lever", r.lever.is_some()),
            ("cosine", r.cosine.is_some()),
            ("speed", r.speed.is_some()),
            ("mass", r.mass.is_some()),
            ("outreach", r.outreach.is_some()),
            ("force", r.force.is_some()),
            ("height", r.height.is_some()),
            ("pressure", r.pressure.is_some()),
            ("area", r.area.is_some()),
        ];
        let mut given: Vec<&'static str> =
            keys.iter().filter(|(_, g)| *g).map(|(k, _)| *k).collect();
        if r.deck_edge_fraction.is_some() {
            given.push("deck_edge_fraction");
        }
        given
    }

    /// Refuses a key the rule does not take.
    fn only(&self, what: &str, allowed: &[&str]) -> Result<(), InputError> {
        match self.given().into_iter().find(|k| !allowed.contains(k)) {
            Some(k) => Err(self.fail(
                k,
                format!(
                    "not a key of {what}{}",
                    if allowed.is_empty() {
                        String::from(", which takes none")
                    } else {
                        format!(" (it takes {})", allowed.join(", "))
                    }
                ),
            )),
            None => Ok(()),
        }
    }

    /// A finite number, above 0 when `positive`.
    fn number(&self, field: &str, v: Option<f64>, positive: bool) -> Result<f64, InputError> {
        let v = v.ok_or_else(|| self.fail(field, "missing"))?;
        if !v.is_finite() || (positive && v <= 0.0) {
            return Err(self.fail(
                field,
                format!(
                    "{v}: expected a {}number",
                    if positive { "positive " } else { "finite " }
                ),
            ));
        }
        Ok(v)
    }

    /// A built-in set into the rule set.
    fn built_in(&self, name: &str, set: &mut CriteriaSet) -> Result<(), InputError> {
        let what = format!("`use = \"{name}\"`");
        match name {
            "IS 2.2" | "IS 2.3" | "MARPOL 28(6)" | "SOLAS 7-2" => self.only(&what, &[])?,
            "IS 3.1 crowding" => {
                self.only(&what, &["moment", "passengers", "passenger_mass", "lever"])?
            }
            "IS 3.1 turning" => self.only(&what, &["speed"])?,
            _ => {
                return Err(self.unknown("use", "rule set", name, &BUILT_IN));
            }
        }
        match name {
            "IS 2.2" => set.intact.extend(is_code_2_2()),
            "IS 2.3" => set.intact.extend(is_code_2_3()),
            "IS 3.1 crowding" => set.intact.push(is_code_3_1_crowding(self.crowding()?)),
            "IS 3.1 turning" => set.intact.push(is_code_3_1_turning(self.number(
                "speed",
                self.r.speed,
                true,
            )?)),
            "MARPOL 28(6)" => set.damage.marpol = true,
            _ => set.damage.solas = true,
        }
        Ok(())
    }

    /// The passengers' heeling: their moment given (N·m), or n passengers
    /// of m kg (the Code's 75 kg a passenger by default) `lever` m off the
    /// centreline.
    fn crowding(&self) -> Result<Heeling, InputError> {
        let r = self.r;
        if r.moment.is_some() {
            let others = [
                ("passengers", r.passengers),
                ("passenger_mass", r.passenger_mass),
                ("lever", r.lever),
            ];
            if let Some((k, _)) = others.iter().find(|(_, v)| v.is_some()) {
                return Err(self.fail(
                    k,
                    "give the moment, or the passengers and their lever, not both",
                ));
            }
            return Ok(Heeling::Moment(self.number("moment", r.moment, true)?));
        }
        let n = self.number("passengers", r.passengers, true)?;
        let m = match r.passenger_mass {
            Some(_) => self.number("passenger_mass", r.passenger_mass, true)?,
            None => 75.0,
        };
        Ok(Heeling::Weight {
            mass: n * m,
            lever: self.number("lever", r.lever, true)?,
        })
    }

    /// The bound: `at_least` or `at_most`, one.
    fn bound(&self) -> Result<(Bound, f64), InputError> {
        match (self.r.at_least, self.r.at_most) {
            (Some(v), None) => Ok((Bound::AtLeast, self.number("at_least", Some(v), false)?)),
            (None, Some(v)) => Ok((Bound::AtMost, self.number("at_most", Some(v), false)?)),
            (Some(_), Some(_)) => {
                Err(self.fail("at_most", "give `at_least` or `at_most`, not both"))
            }
            (None, None) => {
                Err(self.fail("at_least", "missing: the bound, `at_least` or `at_most`"))
            }
        }
    }

    /// An angle in degrees, 0–180, to rad.
    fn angle(&self, field: &str, v: Option<f64>) -> Result<f64, InputError> {
        let a = self.number(field, v, false)?;
        if !(0.0..=180.0).contains(&a) {
            return Err(self.fail(field, format!("{a}°: expected 0 to 180°")));
        }
        Ok(a.to_radians())
    }

    /// A rule of its own.
    fn own(&self, kind: &str) -> Result<Criterion, InputError> {
        let r = self.r;
        let what = format!("a `{kind}` rule");
        let common = ["id", "text", "at_least", "at_most"];
        let with = |extra: &[&'static str]| -> Vec<&'static str> {
            common.iter().chain(extra).copied().collect()
        };
        let (measure, text) = match kind {
            "area" => {
                self.only(&what, &with(&["from", "to", "or_flooding"]))?;
                let (from, to) = (self.angle("from", r.from)?, self.angle("to", r.to)?);
                if to <= from {
                    return Err(self.fail(
                        "to",
                        format!(
                            "{}°: expected beyond from = {}°",
                            r.to.unwrap_or_default(),
                            r.from.unwrap_or_default()
                        ),
                    ));
                }
                let or_flooding = r.or_flooding.unwrap_or(false);
                let text = format!(
                    "area under GZ {}-{} deg{}",
                    r.from.unwrap_or_default(),
                    r.to.unwrap_or_default(),
                    if or_flooding { " (or to flooding)" } else { "" }
                );
                (
                    Measure::Area {
                        from,
                        to,
                        or_flooding,
                    },
                    text,
                )
            }
            "gz-at" => {
                self.only(&what, &with(&["angle"]))?;
                let angle = self.angle("angle", r.angle)?;
                (
                    Measure::GzAt { angle },
                    format!("GZ at {} deg", r.angle.unwrap_or_default()),
                )
            }
            "gz-max" => {
                self.only(&what, &with(&["from"]))?;
                let from = match r.from {
                    Some(_) => self.angle("from", r.from)?,
                    None => 0.0,
                };
                (
                    Measure::GzMax { from },
                    format!("largest GZ at {} deg or more", r.from.unwrap_or(0.0)),
                )
            }
            "angle-of-gz-max" => {
                self.only(&what, &with(&[]))?;
                (Measure::AngleOfGzMax, "angle of maximum GZ".into())
            }
            "range" => {
                self.only(&what, &with(&[]))?;
                (Measure::Range, "range of positive GZ".into())
            }
            "gm" => {
                self.only(&what, &with(&[]))?;
                (Measure::Gm, "initial GM (free surface corrected)".into())
            }
            "heel" => self.heel(&what, &common)?,
            _ => {
                return Err(self.unknown("kind", "kind", kind, &KINDS));
            }
        };
        let (bound, value) = self.bound()?;
        Ok(Criterion {
            id: r.id.clone().unwrap_or_else(|| format!("rule[{}]", self.k)),
            text: r.text.clone().unwrap_or(text),
            measure,
            bound,
            value,
        })
    }

    /// A `heel` rule's heeling lever and its default text.
    fn heel(&self, what: &str, common: &[&'static str]) -> Result<(Measure, String), InputError> {
        let r = self.r;
        let heeling = r.heeling.as_deref().ok_or_else(|| {
            self.fail(
                "heeling",
                format!("missing: what heels her, one of {}", HEELINGS.join(", ")),
            )
        })?;
        let keys: &[&'static str] = match heeling {
            "moment" => &["moment"],
            "crowding" => &["passengers", "passenger_mass", "lever", "moment"],
            "turning" => &["speed"],
            "crane" => &["mass", "outreach"],
            "towing" => &["force", "height"],
            "wind" => &["pressure", "area", "height"],
            "lever" => &["lever", "cosine"],
            _ => {
                return Err(self.unknown("heeling", "heeling", heeling, &HEELINGS));
            }
        };
        let allowed: Vec<&'static str> = common
            .iter()
            .chain(["heeling", "deck_edge_fraction"].iter())
            .chain(keys)
            .copied()
            .collect();
        self.only(what, &allowed)?;
        let lever = match heeling {
            "moment" => Heeling::Moment(self.number("moment", r.moment, true)?),
            "crowding" => self.crowding()?,
            "turning" => Heeling::Turning {
                speed: self.number("speed", r.speed, true)?,
            },
            "crane" => Heeling::Weight {
                mass: self.number("mass", r.mass, true)?,
                lever: self.number("outreach", r.outreach, true)?,
            },
            "towing" => Heeling::Force {
                force: self.number("force", r.force, true)?,
                height: self.number("height", r.height, true)?,
            },
            "wind" => Heeling::Wind {
                pressure: self.number("pressure", r.pressure, true)?,
                area: self.number("area", r.area, true)?,
                height: self.number("height", r.height, true)?,
            },
            _ => Heeling::Lever {
                upright: self.number("lever", r.lever, true)?,
                cosine: r.cosine.unwrap_or(true),
            },
        };
        let deck_edge_fraction = match r.deck_edge_fraction {
            None => None,
            Some(f) if f.is_finite() && f > 0.0 && f <= 1.0 => Some(f),
            Some(f) => {
                return Err(self.fail(
                    "deck_edge_fraction",
                    format!("{f}: expected above 0 and at most 1"),
                ));
            }
        };
        Ok((
            Measure::Heel {
                heeling: lever,
                deck_edge_fraction,
            },
            format!("heel under the {heeling} lever"),
        ))
    }
}
