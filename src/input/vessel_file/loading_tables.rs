//! A loading condition's items and tank fillings from CSV tables, as a
//! spreadsheet exports them (`[loading] items = "…csv"`, `fillings =
//! "…csv"`; docs/vessel-format.md). The first row names the columns, each
//! with its unit; `#` lines are comments; an empty cell is an absent value.
//! Cells are split by commas, or by semicolons where the header has
//! semicolons and no comma (a spreadsheet's export where the decimal mark
//! is a comma: its numbers must still use a point); a byte-order mark and
//! CRLF line ends are taken as they come.
//!
//! Items: `name`, `mass_kg` or `mass_t`, `x_m`, optional `y_m`, `z_m` or
//! `kg_m`, optional `length_m`. Fillings: `tank` (a `[[tank]]`'s name) and
//! one of `percent`, `volume_m3`, `mass_kg`, `mass_t`, `level_m`, `ullage_m`,
//! with an optional `density_kg_m3`.
//!
//! ```
//! use hydro::input::vessel_file::loading_tables::parse_items;
//! use std::path::Path;
//!
//! let text = "name,mass_t,x_m,y_m,kg_m,length_m\nhold 1,850,12.5,,4.1,20\ncrane,35,-20,3,9.5,\n";
//! let items = parse_items(Path::new("cargo.csv"), text).unwrap();
//! assert_eq!(items[0].name, "hold 1");
//! assert_eq!(items[0].mass, 850.0e3);
//! assert_eq!(items[0].length, Some(20.0));
//! assert_eq!((items[1].y, items[1].kg, items[1].length), (Some(3.0), Some(9.5), None));
//! // A mistake names the file, the line and the column.
//! let e = parse_items(Path::new("cargo.csv"), "name,mass_t,x_m,kg_m\nhold,-5,1,2\n").unwrap_err();
//! assert!(e.to_string().contains("cargo.csv: line 2, column mass_t"), "{e}");
//! ```

use super::schema::{ItemSection, TankSection, VesselFile};
use crate::input::{InputError, finite_number};
use std::path::{Path, PathBuf};

/// Rows a table may hold.
pub const MOST_ROWS: usize = 100_000;

/// The item columns, with each one's factor to SI.
const ITEM_COLUMNS: [(&str, f64); 8] = [
    ("name", 1.0),
    ("mass_kg", 1.0),
    ("mass_t", 1000.0),
    ("x_m", 1.0),
    ("y_m", 1.0),
    ("z_m", 1.0),
    ("kg_m", 1.0),
    ("length_m", 1.0),
];

/// The filling columns, with each one's factor to SI.
const FILLING_COLUMNS: [(&str, f64); 8] = [
    ("tank", 1.0),
    ("percent", 1.0),
    ("volume_m3", 1.0),
    ("mass_kg", 1.0),
    ("mass_t", 1000.0),
    ("level_m", 1.0),
    ("ullage_m", 1.0),
    ("density_kg_m3", 1.0),
];

/// A table's rows: each its line number and its cells by the header's
/// columns (known ones only, each once).
struct Table {
    columns: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

impl Table {
    fn parse(path: &Path, text: &str, known: &[(&str, f64)]) -> Result<Table, InputError> {
        let fail = |line: usize, m: String| InputError::new(path, format!("line {line}: {m}"));
        // A spreadsheet's export may start with a byte-order mark, and
        // where the decimal mark is a comma its cells are split by ';'.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let header_line = text
            .lines()
            .find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            .unwrap_or("");
        let delimiter = if header_line.contains(';') && !header_line.contains(',') {
            b';'
        } else {
            b','
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .delimiter(delimiter)
            .comment(Some(b'#'))
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let mut records = reader.records();
        let mut header: Option<(usize, Vec<String>)> = None;
        let mut rows = Vec::new();
        for record in records.by_ref() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| p.line() as usize);
                fail(line, format!("not CSV: {e}"))
            })?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let cells: Vec<String> = record.iter().map(str::to_string).collect();
            if cells.iter().all(String::is_empty) {
                continue;
            }
            match &header {
                None => {
                    let columns: Vec<String> = cells.iter().map(|c| c.to_lowercase()).collect();
                    for (k, c) in columns.iter().enumerate() {
                        if !known.iter().any(|(name, _)| name == c) {
                            let names: Vec<&str> = known.iter().map(|(n, _)| *n).collect();
                            return Err(fail(
                                line,
                                format!(
                                    "column '{}': expected one of {}",
                                    cells[k],
                                    names.join(", ")
                                ),
                            ));
                        }
                        if columns[..k].contains(c) {
                            return Err(fail(line, format!("column '{c}' twice")));
                        }
                    }
                    header = Some((line, columns));
                }
                Some((_, columns)) => {
                    if cells.len() > columns.len() {
                        return Err(fail(
                            line,
                            format!(
                                "{} cells: the header names {} columns",
                                cells.len(),
                                columns.len()
                            ),
                        ));
                    }
                    if rows.len() >= MOST_ROWS {
                        return Err(fail(line, format!("more than {MOST_ROWS} rows")));
                    }
                    rows.push((line, cells));
                }
            }
        }
        let (_, columns) = header.ok_or_else(|| {
            InputError::new(path, "no header row: expected the columns' names first")
        })?;
        Ok(Table { columns, rows })
    }

    fn has(&self, column: &str) -> bool {
        self.columns.iter().any(|c| c == column)
    }

    /// A row's cell of `column`, `None` when the column is absent or the
    /// cell empty.
    fn cell<'a>(&self, row: &'a [String], column: &str) -> Option<&'a str> {
        let k = self.columns.iter().position(|c| c == column)?;
        row.get(k).map(String::as_str).filter(|c| !c.is_empty())
    }
}

/// Which numbers a column takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Sign {
    Any,
    NotNegative,
    Positive,
}

/// A row of a table, by its line.
struct Row<'a> {
    path: &'a Path,
    table: &'a Table,
    line: usize,
    cells: &'a [String],
}

impl Row<'_> {
    fn missing(&self, what: &str) -> InputError {
        InputError::new(self.path, format!("line {}: missing {what}", self.line))
    }

    /// The cell of `column` as a number in SI by `factor`, finite and of
    /// the column's sign, if given.
    fn value(&self, column: &str, factor: f64, sign: Sign) -> Result<Option<f64>, InputError> {
        let Some(cell) = self.table.cell(self.cells, column) else {
            return Ok(None);
        };
        let fail = |why: &str| {
            InputError::new(
                self.path,
                format!(
                    "line {}, column {column}: '{cell}': expected {why}",
                    self.line
                ),
            )
        };
        let v = finite_number(cell.as_bytes()).ok_or_else(|| fail("a finite number"))?;
        match sign {
            Sign::Positive if v <= 0.0 => Err(fail("a number above 0")),
            Sign::NotNegative if v < 0.0 => Err(fail("a number not below 0")),
            _ => Ok(Some(v * factor)),
        }
    }

    /// The one of `choices` the row gives, as (column, SI value); an error
    /// when it gives more than one.
    fn one_of(
        &self,
        choices: &[(&str, f64)],
        sign: Sign,
    ) -> Result<Option<(String, f64)>, InputError> {
        let given: Vec<&(&str, f64)> = choices
            .iter()
            .filter(|(c, _)| self.table.cell(self.cells, c).is_some())
            .collect();
        match given.as_slice() {
            [] => Ok(None),
            [(column, factor)] => Ok(self
                .value(column, *factor, sign)?
                .map(|v| (column.to_string(), v))),
            many => Err(InputError::new(
                self.path,
                format!(
                    "line {}: {} given: expected one of them",
                    self.line,
                    many.iter()
                        .map(|(c, _)| *c)
                        .collect::<Vec<_>>()
                        .join(" and ")
                ),
            )),
        }
    }
}

/// A table's rows, each with its path and line.
fn rows<'a>(path: &'a Path, table: &'a Table) -> impl Iterator<Item = Row<'a>> {
    table.rows.iter().map(move |(line, cells)| Row {
        path,
        table,
        line: *line,
        cells,
    })
}

/// The items of an items table, each as an `[[item]]` would give it.
pub fn parse_items(path: &Path, text: &str) -> Result<Vec<ItemSection>, InputError> {
    let table = Table::parse(path, text, &ITEM_COLUMNS)?;
    for needed in ["name", "x_m"] {
        if !table.has(needed) {
            return Err(InputError::new(
                path,
                format!("missing the column '{needed}'"),
            ));
        }
    }
    rows(path, &table)
        .map(|row| {
            let name = table
                .cell(row.cells, "name")
                .ok_or_else(|| row.missing("the name"))?;
            let mass = row
                .one_of(&ITEM_COLUMNS[1..3], Sign::Positive)?
                .ok_or_else(|| row.missing("the mass (mass_kg or mass_t)"))?
                .1;
            let x = row
                .value("x_m", 1.0, Sign::Any)?
                .ok_or_else(|| row.missing("x_m"))?;
            let (column, height) = row
                .one_of(&ITEM_COLUMNS[5..7], Sign::Any)?
                .ok_or_else(|| row.missing("the height (z_m or kg_m)"))?;
            let (z, kg) = if column == "z_m" {
                (Some(height), None)
            } else {
                (None, Some(height))
            };
            Ok(ItemSection {
                name: name.to_string(),
                mass,
                x,
                y: row.value("y_m", 1.0, Sign::Any)?,
                z,
                kg,
                length: row.value("length_m", 1.0, Sign::Positive)?,
                origin: Some(format!("{} line {}", path.display(), row.line)),
            })
        })
        .collect()
}

/// A tank's filling from a fillings table: the tank's name, the filling
/// as (column, SI value), the density if given, and the line.
#[derive(Debug, Clone, PartialEq)]
pub struct Filling {
    pub tank: String,
    pub filling: (String, f64),
    pub density: Option<f64>,
    pub line: usize,
}

/// The fillings of a fillings table.
pub fn parse_fillings(path: &Path, text: &str) -> Result<Vec<Filling>, InputError> {
    let table = Table::parse(path, text, &FILLING_COLUMNS)?;
    if !table.has("tank") {
        return Err(InputError::new(path, "missing the column 'tank'"));
    }
    let mut seen: Vec<String> = Vec::new();
    rows(path, &table)
        .map(|row| {
            let tank = table
                .cell(row.cells, "tank")
                .ok_or_else(|| row.missing("the tank's name"))?;
            if seen.iter().any(|t| t == tank) {
                return Err(InputError::new(
                    path,
                    format!("line {}: tank '{tank}' filled twice", row.line),
                ));
            }
            seen.push(tank.to_string());
            let filling = row
                .one_of(&FILLING_COLUMNS[1..7], Sign::NotNegative)?
                .ok_or_else(|| {
                    row.missing(
                        "the filling (percent, volume_m3, mass_kg, mass_t, level_m or ullage_m)",
                    )
                })?;
            Ok(Filling {
                tank: tank.to_string(),
                filling,
                density: row.value("density_kg_m3", 1.0, Sign::Positive)?,
                line: row.line,
            })
        })
        .collect()
}

/// `[loading]`'s tables merged into the file: the items appended after the
/// `[[item]]`s, each filling put on its `[[tank]]` in place of the file's
/// own (a note says so). Paths are relative to the vessel file at `path`.
pub fn merge_tables(path: &Path, file: &mut VesselFile) -> Result<Vec<String>, InputError> {
    let Some(loading) = file.loading.clone() else {
        return Ok(Vec::new());
    };
    let beside = |name: &str| -> PathBuf { crate::input::folder_of(path).join(name) };
    let mut notes = Vec::new();
    if let Some(items) = &loading.items {
        let table = beside(items);
        file.item.extend(parse_items(&table, &table_text(&table)?)?);
    }
    if let Some(fillings) = &loading.fillings {
        let table = beside(fillings);
        for f in parse_fillings(&table, &table_text(&table)?)? {
            let Some(tank) = file.tank.iter_mut().find(|t| t.name == f.tank) else {
                let names: Vec<&str> = file.tank.iter().map(|t| t.name.as_str()).collect();
                let near = crate::input::nearest_name(&f.tank, &names)
                    .map(|n| format!(" (did you mean '{n}'?)"))
                    .unwrap_or_default();
                return Err(InputError::new(
                    &table,
                    format!("line {}: no [[tank]] named '{}'{near}", f.line, f.tank),
                ));
            };
            if filled(tank) {
                notes.push(format!(
                    "tank '{}': its filling from {} line {} replaces the vessel file's",
                    tank.name,
                    table.display(),
                    f.line
                ));
            }
            set_filling(tank, &f);
        }
    }
    Ok(notes)
}

/// Whether a `[[tank]]` gives its own filling.
fn filled(t: &TankSection) -> bool {
    t.volume.is_some()
        || t.percent.is_some()
        || t.level.is_some()
        || t.ullage.is_some()
        || t.mass.is_some()
}

/// A tank's filling set from a table's row, the file's own cleared.
fn set_filling(t: &mut TankSection, f: &Filling) {
    t.volume = None;
    t.percent = None;
    t.level = None;
    t.ullage = None;
    t.mass = None;
    let v = Some(f.filling.1);
    match f.filling.0.as_str() {
        "percent" => t.percent = v,
        "volume_m3" => t.volume = v,
        "level_m" => t.level = v,
        "ullage_m" => t.ullage = v,
        _ => t.mass = v,
    }
    if f.density.is_some() {
        t.density = f.density;
    }
}

/// A loading table's text, under the vessel documents' bound (it is part of
/// the condition), refused at its first over-long line.
fn table_text(path: &Path) -> Result<String, InputError> {
    use crate::input::file_access::{SizeLimit, read_table_text};
    read_table_text(path, SizeLimit::Document)
}
