//! `hydro._hydro`: the Python front over `hydro::ops`, as `src/cmd/` is the
//! command line's. A vessel is read once ([`Vessel`]); each method takes the
//! command's options as keyword arguments, calls the request of `hydro::ops`
//! and returns its result as the CLI's JSON would print it ([`Report`]).
//! Warnings go to Python's `warnings` module (category `HydroWarning`),
//! errors are exceptions carrying the CLI's one-line message. Nothing is
//! computed here.

use hydro::input::InputError as HydroInputError;
use hydro::input::vessel_file::{LoadedVessel, load_vessel, load_vessel_text};
use hydro::ops::{self, Reply, RequestError};
use hydro::output::Format;
use hydro::output::results::CommandOutput;
use hydro::physics::Notice;
use hydro::physics::motion::period_study::About;
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

create_exception!(_hydro, HydroError, PyException, "Any error of hydro.");
create_exception!(
    _hydro,
    InputError,
    HydroError,
    "A file, a field or a line that cannot be read (the CLI's exit status 2)."
);
create_exception!(
    _hydro,
    PhysicsError,
    HydroError,
    "Data that cannot give a physical answer."
);
create_exception!(
    _hydro,
    OptionsError,
    HydroError,
    "An option out of its range, or one that does not fit the vessel (the CLI's bad usage)."
);
create_exception!(
    _hydro,
    HydroWarning,
    PyUserWarning,
    "A warning hydro gives about its input or its answer (the CLI's `hydro: warning:` lines)."
);

/// The exception of a reader's error, with its file, field and line.
fn input_error(e: &HydroInputError) -> PyErr {
    let err = InputError::new_err(e.to_string());
    Python::attach(|py| {
        let value = err.value(py);
        let _ = value.setattr("file", e.file.display().to_string());
        let _ = value.setattr("field", e.field.clone());
        let _ = value.setattr("line", e.line);
    });
    err
}

fn request_error(e: RequestError) -> PyErr {
    match &e {
        RequestError::Input(input) => input_error(input),
        RequestError::Physics { .. } => PhysicsError::new_err(e.to_string()),
        RequestError::Options(_) => OptionsError::new_err(e.to_string()),
    }
}

/// Warnings to Python's `warnings`; notes kept for the report.
fn warn_all(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    let category = py.get_type::<HydroWarning>();
    for w in warnings {
        PyErr::warn(py, &category, &std::ffi::CString::new(w.as_str())?, 1)?;
    }
    Ok(())
}

/// A command's result: `to_dict()` is the CLI's JSON (`--format json`);
/// `notes` the CLI's `hydro: note:` lines; `check_failed` the CLI's exit
/// status 1 (a requested check failed).
#[pyclass(frozen, module = "hydro")]
struct Report {
    json: String,
    #[pyo3(get)]
    notes: Vec<String>,
    #[pyo3(get)]
    check_failed: bool,
}

#[pymethods]
impl Report {
    /// The result as the CLI's `--format json` prints it: the same keys,
    /// units in their names, the same numbers.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?
            .call_method1("loads", (self.json.as_str(),))
    }

    /// The JSON text itself.
    fn to_json(&self) -> String {
        self.json.clone()
    }

    /// A key of the result, as in `to_dict()[name]`.
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        let dict = self.to_dict(py)?;
        let dict = dict.cast::<PyDict>()?;
        dict.get_item(name)?
            .ok_or_else(|| pyo3::exceptions::PyAttributeError::new_err(name.to_string()))
    }

    fn __repr__(&self) -> String {
        let head: String = self.json.chars().take(120).collect();
        format!("hydro.Report({head}…)")
    }
}

/// The typed result as the CLI prints it, its notices split.
fn report<T: CommandOutput>(py: Python<'_>, vessel: &Vessel, reply: Reply<T>) -> PyResult<Report> {
    let printed = reply
        .output
        .report(Format::Json)
        .map_err(|e| HydroError::new_err(e.to_string()))?
        .finished();
    let file = vessel.loaded.path.display().to_string();
    if let Some(message) = printed.non_finite_message(Some(&file)) {
        return Err(PhysicsError::new_err(message));
    }
    let mut notes = vessel.loaded.notes.clone();
    let mut warnings = Vec::new();
    for n in reply.notices {
        match n {
            Notice::Note(t) => notes.push(t),
            Notice::Warning(t) => warnings.push(t),
        }
    }
    warn_all(py, &warnings)?;
    Ok(Report {
        json: serde_json::to_string(&printed.json)
            .map_err(|e| HydroError::new_err(e.to_string()))?,
        notes,
        check_failed: reply.check_failed,
    })
}

/// A vessel read once: every method computes from it without reading its
/// files again.
#[pyclass(frozen, module = "hydro")]
struct Vessel {
    loaded: LoadedVessel,
}

impl Vessel {
    /// The vessel, its reader's warnings given.
    fn read(py: Python<'_>, loaded: Result<LoadedVessel, HydroInputError>) -> PyResult<Vessel> {
        let loaded = loaded.map_err(|e| input_error(&e))?;
        warn_all(py, &loaded.warnings)?;
        Ok(Vessel { loaded })
    }
}

#[pymethods]
impl Vessel {
    /// A vessel file (.toml or .json) and the data files it names.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Vessel> {
        let loaded = py.detach(|| load_vessel(&path));
        Vessel::read(py, loaded)
    }

    /// A vessel file's text (TOML, or JSON when it starts with `{`); the
    /// files it names are found from `path`'s folder.
    #[staticmethod]
    #[pyo3(
        signature = (text, path = PathBuf::from("vessel.toml")),
        text_signature = "(text, path='vessel.toml')"
    )]
    fn from_text(py: Python<'_>, text: &str, path: PathBuf) -> PyResult<Vessel> {
        let loaded = py.detach(|| load_vessel_text(&path, text));
        Vessel::read(py, loaded)
    }

    /// The vessel's name.
    #[getter]
    fn name(&self) -> String {
        self.loaded.vessel.name.clone()
    }

    /// `hydro gm`: GM_T and GM_L with their corrections against the
    /// criteria; `check_failed` when one is not met.
    #[pyo3(signature = (*, gmt_min = 0.15, gml_min = None))]
    fn gm(&self, py: Python<'_>, gmt_min: f64, gml_min: Option<f64>) -> PyResult<Report> {
        let request = ops::gm::GmRequest { gmt_min, gml_min };
        let reply = py
            .detach(|| ops::gm::gm(&self.loaded, &request))
            .map_err(request_error)?;
        report(py, self, reply)
    }

    /// `hydro restoring`: G about `about` ("co", "cf" or (x, y, z) in
    /// metres from CO, BODY axes) and, given `z` (m) or `phi`, `theta`
    /// (degrees), g(η) at that attitude about the same point.
    #[pyo3(signature = (*, about = None, z = None, phi = None, theta = None))]
    fn restoring(
        &self,
        py: Python<'_>,
        about: Option<&Bound<'_, PyAny>>,
        z: Option<f64>,
        phi: Option<f64>,
        theta: Option<f64>,
    ) -> PyResult<Report> {
        use ops::restoring::{RestoringPoint, RestoringRequest, attitude_in_degrees};
        let about = match about {
            None => RestoringPoint::Co,
            Some(a) => match a.extract::<String>() {
                Ok(name) => match name.to_ascii_lowercase().as_str() {
                    "co" => RestoringPoint::Co,
                    "cf" => RestoringPoint::Cf,
                    _ => {
                        return Err(OptionsError::new_err(format!(
                            "about: expected \"co\", \"cf\" or (x, y, z) in metres, got {name:?}"
                        )));
                    }
                },
                Err(_) => {
                    let [x, y, z]: [f64; 3] = a.extract().map_err(|_| {
                        OptionsError::new_err(
                            "about: expected \"co\", \"cf\" or (x, y, z) in metres",
                        )
                    })?;
                    RestoringPoint::At(hydro::physics::Vector3::new(x, y, z))
                }
            },
        };
        let attitude = attitude_in_degrees(z, phi, theta).map_err(request_error)?;
        let request = RestoringRequest { about, attitude };
        let reply = py
            .detach(|| ops::restoring::restoring(&self.loaded, &request))
            .map_err(request_error)?;
        report(py, self, reply)
    }

    /// `hydro periods`: natural periods, decoupled about `about` ("cf",
    /// "cg" or "co"; default the CF, or the CG without a waterplane) and
    /// coupled, from `start` rad/s, at `draft` m between the file's
    /// loading conditions.
    #[pyo3(signature = (*, about = None, start = 0.5, draft = None))]
    fn periods(
        &self,
        py: Python<'_>,
        about: Option<&str>,
        start: f64,
        draft: Option<f64>,
    ) -> PyResult<Report> {
        let about = match about {
            None => None,
            Some("cf") => Some(About::Cf),
            Some("cg") => Some(About::Cg),
            Some("co") => Some(About::Co),
            Some(other) => {
                return Err(OptionsError::new_err(format!(
                    "about: expected \"cf\", \"cg\" or \"co\", got {other:?}"
                )));
            }
        };
        let request = ops::periods::PeriodsRequest {
            about,
            start,
            draft,
        };
        let reply = py
            .detach(|| ops::periods::periods(&self.loaded, &request))
            .map_err(request_error)?;
        report(py, self, reply)
    }
}

#[pymodule]
fn _hydro(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Vessel>()?;
    m.add_class::<Report>()?;
    m.add("HydroError", py.get_type::<HydroError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("PhysicsError", py.get_type::<PhysicsError>())?;
    m.add("OptionsError", py.get_type::<OptionsError>())?;
    m.add("HydroWarning", py.get_type::<HydroWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
