//! Several loading conditions in one vessel file: `[[hydrodynamics.condition]]`,
//! each a draught with its own hydrodynamic data and, where it gives them, its
//! own sections (particulars, gravity, buoyancy, waterplane, metacentric,
//! inertia). Each condition is built exactly as the whole file would be with its
//! data and sections in place, so every check and default of one condition
//! applies to each.

use super::field_check::Check;
use super::loaded::{LoadedCondition, LoadedVessel};
use super::schema::{HydrodynamicsSection, VesselFile};
use crate::input::InputError;
use std::path::Path;

/// True when the section holds data of its own (a run, a table, rows, constants)
/// or fields that only a condition may hold.
fn data_fields(h: &HydrodynamicsSection) -> Vec<&'static str> {
    [
        ("wamit", h.wamit.is_some()),
        ("body", h.body.is_some()),
        ("veres", h.veres.is_some()),
        ("speed", h.speed.is_some()),
        ("nemoh", h.nemoh.is_some()),
        ("capytaine", h.capytaine.is_some()),
        ("rotation_centre", h.rotation_centre.is_some()),
        ("table", h.table.is_some()),
        ("rows", h.rows.is_some()),
        ("added_mass", h.added_mass.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, given)| given.then_some(name))
    .collect()
}

fn condition_only_fields(h: &HydrodynamicsSection) -> Vec<&'static str> {
    [
        ("draft", h.draft.is_some()),
        ("particulars", h.particulars.is_some()),
        ("gravity", h.gravity.is_some()),
        ("buoyancy", h.buoyancy.is_some()),
        ("waterplane", h.waterplane.is_some()),
        ("metacentric", h.metacentric.is_some()),
        ("inertia", h.inertia.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, given)| given.then_some(name))
    .collect()
}

/// The data file or folder a condition names, if any.
fn data_path(h: &HydrodynamicsSection) -> Option<&str> {
    [&h.wamit, &h.veres, &h.nemoh, &h.capytaine, &h.table]
        .into_iter()
        .find_map(|p| p.as_deref())
}

/// Refuses condition-only fields outside a condition.
pub(super) fn check_single_condition(
    c: &Check,
    h: &HydrodynamicsSection,
) -> Result<(), InputError> {
    match condition_only_fields(h).first() {
        Some(name) => Err(c.fail(
            &format!("hydrodynamics.{name}"),
            "belongs inside a [[hydrodynamics.condition]] (a loading condition's draught and sections)",
        )),
        None => Ok(()),
    }
}

/// How one condition's vessel is built (`build_vessel`, passed in so that
/// this module needs only the types it fills).
type BuildOne = dyn Fn(&Path, VesselFile) -> Result<LoadedVessel, InputError>;

/// The vessel of the first condition listed (what the commands other than
/// `periods` see), with every condition sorted by draught; each condition's
/// vessel built by `build`.
pub(super) fn build_conditions(
    path: &Path,
    file: VesselFile,
    build: &BuildOne,
) -> Result<LoadedVessel, InputError> {
    let c = Check { path };
    let h = file.hydrodynamics.as_ref().expect("called with conditions");
    if let Some(name) = data_fields(h).first() {
        return Err(c.fail(
            &format!("hydrodynamics.{name}"),
            "with [[hydrodynamics.condition]] entries, give the data inside each condition",
        ));
    }
    check_single_condition(&c, h)?;
    let mut conditions: Vec<LoadedCondition> = Vec::new();
    let mut first: Option<LoadedVessel> = None;
    let mut said: Vec<String> = Vec::new();
    for (k, cond) in h.condition.iter().enumerate() {
        let field = format!("hydrodynamics.condition[{k}]");
        let (f, draft) = condition_file(&c, &file, &field, cond)?;
        let loaded = build(path, f).map_err(|e| within(e, path, &field))?;
        let dynamics = loaded
            .dynamics
            .clone()
            .expect("a condition's data give its dynamics");
        if let Some(other) = conditions.iter().find(|o| o.draft == draft) {
            return Err(c.fail(
                &format!("{field}.draft"),
                format!(
                    "{draft} m is also the draught of condition {}; each condition needs its own",
                    other.index
                ),
            ));
        }
        conditions.push(LoadedCondition {
            index: k,
            draft,
            vessel: loaded.vessel.clone(),
            dynamics,
        });
        // A note every condition repeats for its own data file is said once.
        let data = data_path(cond);
        let general = |n: &str| match data {
            Some(d) => n.replace(d, "{data}"),
            None => n.to_string(),
        };
        match &mut first {
            None => {
                said = loaded.notes.iter().map(|n| general(n)).collect();
                first = Some(loaded);
            }
            Some(f) => {
                for n in loaded.notes {
                    let g = general(&n);
                    if !said.contains(&g) {
                        said.push(g);
                        f.notes.push(n);
                    }
                }
            }
        }
    }
    let mut base = first
        .ok_or_else(|| c.fail("hydrodynamics.condition", "expected at least one condition"))?;
    conditions.sort_by(|a, b| a.draft.total_cmp(&b.draft));
    base.conditions = conditions;
    Ok(base)
}

/// The vessel file of one condition: the file with the condition's sections
/// in place of its own and its draught as the particulars' draught, and that
/// draught.
fn condition_file(
    c: &Check,
    file: &VesselFile,
    field: &str,
    cond: &HydrodynamicsSection,
) -> Result<(VesselFile, f64), InputError> {
    let draft = cond.draft.ok_or_else(|| {
        c.fail(
            &format!("{field}.draft"),
            "missing: expected the condition's draught (m)",
        )
    })?;
    let draft = c.positive(&format!("{field}.draft"), draft)?;
    if !cond.condition.is_empty() {
        return Err(c.fail(
            &format!("{field}.condition"),
            "a condition cannot hold conditions",
        ));
    }
    let mut f = file.clone();
    let mut data = cond.clone();
    macro_rules! take_section {
        ($($name:ident),*) => {$(
            if let Some(s) = data.$name.take() {
                f.$name = Some(s);
            }
        )*};
    }
    take_section!(
        particulars,
        gravity,
        buoyancy,
        waterplane,
        metacentric,
        inertia
    );
    data.draft = None;
    // The condition's draught is the file's for it (heights above the keel
    // are measured from it).
    if let Some(p) = f.particulars.as_mut() {
        match (p.draft, &cond.particulars) {
            (Some(d), Some(_)) if d != draft => {
                return Err(c.fail(
                    &format!("{field}.particulars.draft"),
                    format!("{d} m differs from the condition's draft {draft} m"),
                ));
            }
            _ => p.draft = Some(draft),
        }
    }
    f.hydrodynamics = Some(data);
    Ok((f, draft))
}

/// An error of condition `field`'s build names the condition, when it is the
/// vessel file's own (a data file's error names that file and line already).
fn within(mut e: InputError, path: &Path, field: &str) -> InputError {
    if e.file == path {
        e.field = Some(match e.field.take() {
            Some(f) => format!("{field}: {f}"),
            None => field.to_string(),
        });
    }
    e
}
