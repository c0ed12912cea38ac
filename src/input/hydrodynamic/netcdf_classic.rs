//! A reader for NetCDF-3 classic and 64-bit-offset files (the format Capytaine's
//! datasets are written in when exported without HDF5): the header's
//! dimensions, attributes and variables, and a variable's values as f64 or
//! bytes. Every count and offset is checked against the file's length before it
//! is used, so a damaged file is an error, never a huge allocation. Record
//! (unlimited) variables are not read. Format: Unidata, "The NetCDF Classic
//! Format Specification".
//!
//! A classic file of one dimension `omega` (2) and one double variable over it,
//! written byte by byte after the specification:
//!
//! ```
//! use hydro::input::hydrodynamic::netcdf_classic::NetcdfFile;
//!
//! let name = |s: &str| {
//!     let mut b = (s.len() as u32).to_be_bytes().to_vec();
//!     b.extend(s.as_bytes());
//!     b.resize(4 + s.len().div_ceil(4) * 4, 0);
//!     b
//! };
//! let mut bytes = b"CDF\x01".to_vec();
//! bytes.extend(0u32.to_be_bytes()); // no records
//! bytes.extend([0, 0, 0, 0x0A, 0, 0, 0, 1]); // one dimension
//! bytes.extend(name("omega"));
//! bytes.extend(2u32.to_be_bytes());
//! bytes.extend([0u8; 8]); // no global attributes
//! bytes.extend([0, 0, 0, 0x0B, 0, 0, 0, 1]); // one variable
//! bytes.extend(name("omega"));
//! bytes.extend(1u32.to_be_bytes()); // of one dimension,
//! bytes.extend(0u32.to_be_bytes()); // dimension 0
//! bytes.extend([0u8; 8]); // no attributes
//! bytes.extend(6u32.to_be_bytes()); // NC_DOUBLE
//! bytes.extend(16u32.to_be_bytes()); // its size
//! let begin = bytes.len() as u32 + 4;
//! bytes.extend(begin.to_be_bytes());
//! bytes.extend(0.5f64.to_be_bytes());
//! bytes.extend(1.5f64.to_be_bytes());
//! let file = NetcdfFile::parse(&bytes).unwrap();
//! assert_eq!(file.dim("omega"), Some(2));
//! assert_eq!(file.f64s("omega").unwrap(), [0.5, 1.5]);
//! // Cut short, it is an error, not a read past the end.
//! assert!(NetcdfFile::parse(&bytes[..bytes.len() - 8]).and_then(|f| f.f64s("omega")).is_err());
//! ```

/// A variable's place in the file.
#[derive(Debug, Clone, PartialEq)]
struct Variable {
    name: String,
    dims: Vec<usize>,
    /// The dimensions' names, in the variable's (C) order.
    dim_names: Vec<String>,
    nc_type: u32,
    begin: u64,
}

/// A parsed header over the file's bytes.
#[derive(Debug)]
pub struct NetcdfFile<'a> {
    bytes: &'a [u8],
    dims: Vec<(String, usize)>,
    vars: Vec<Variable>,
}

/// Why a file is not a NetCDF-3 dataset this reader takes.
pub type NetcdfError = String;

struct Cursor<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], NetcdfError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| format!("the header ends early (byte {})", self.at))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, NetcdfError> {
        let b = self.take(4)?;
        Ok(u32::from_be_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn u64(&mut self) -> Result<u64, NetcdfError> {
        let b = self.take(8)?;
        Ok(u64::from_be_bytes([
            b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7],
        ]))
    }
    /// A count that must fit in what is left of the file at `unit` bytes each.
    fn count(&mut self, unit: usize) -> Result<usize, NetcdfError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(unit.max(1)) > self.bytes.len() - self.at {
            return Err(format!(
                "a count of {n} at byte {} is larger than the file",
                self.at - 4
            ));
        }
        Ok(n)
    }
    fn name(&mut self) -> Result<String, NetcdfError> {
        let n = self.count(1)?;
        let s = self.take(n)?;
        self.take((4 - n % 4) % 4)?;
        String::from_utf8(s.to_vec()).map_err(|_| "a name that is not UTF-8".to_string())
    }
    /// An attribute list: skipped (names and values are not needed here).
    fn skip_attributes(&mut self) -> Result<(), NetcdfError> {
        let tag = self.u32()?;
        let n = self.count(12)?;
        if tag == 0 && n == 0 {
            return Ok(());
        }
        if tag != 0x0C {
            return Err(format!(
                "expected an attribute list at byte {}",
                self.at - 8
            ));
        }
        for _ in 0..n {
            self.name()?;
            let size = type_size(self.u32()?)?;
            let count = self.count(size)?;
            let len = count * size;
            self.take(len + (4 - len % 4) % 4)?;
        }
        Ok(())
    }
}

fn type_size(nc_type: u32) -> Result<usize, NetcdfError> {
    match nc_type {
        1 | 2 => Ok(1), // byte, char
        3 => Ok(2),     // short
        4 | 5 => Ok(4), // int, float
        6 => Ok(8),     // double
        t => Err(format!("unknown data type {t}")),
    }
}

/// A variable's stored size (its `vsize`) against its type and shape: the
/// values' bytes rounded up to four (NetCDF's classic format), per record
/// for a record variable (its first dimension's length 0 in the list). A
/// type that disagrees (a double read as a float) is a damaged header.
fn check_stored_size(
    name: &str,
    shape: &[usize],
    type_size: usize,
    vsize: u32,
) -> Result<(), NetcdfError> {
    let per_record = match shape.first() {
        Some(0) => &shape[1..],
        _ => shape,
    };
    let Some(bytes) = per_record
        .iter()
        .try_fold(type_size, |acc, &n| acc.checked_mul(n))
    else {
        return Ok(());
    };
    let padded = bytes.div_ceil(4) * 4;
    // vsize saturates at 2³² − 1 for a variable of 4 GiB or more; a record
    // variable alone in its record is not padded.
    let stated = vsize as usize;
    if vsize == u32::MAX || stated == padded || stated == bytes {
        return Ok(());
    }
    Err(format!(
        "variable '{name}': its {}-byte type and shape ({} bytes) disagree with the {stated} bytes the header gives it: the header is damaged",
        type_size, padded
    ))
}

impl<'a> NetcdfFile<'a> {
    pub fn parse(bytes: &'a [u8]) -> Result<NetcdfFile<'a>, NetcdfError> {
        let mut c = Cursor { bytes, at: 0 };
        let magic = c.take(4)?;
        let offset64 = match magic {
            b"CDF\x01" => false,
            b"CDF\x02" => true,
            _ => return Err("not a NetCDF-3 file (no 'CDF' 1 or 2 at its start)".into()),
        };
        let _numrecs = c.u32()?;
        let mut dims = Vec::new();
        let tag = c.u32()?;
        let n = c.count(8)?;
        if !(tag == 0 && n == 0) {
            if tag != 0x0A {
                return Err("expected the dimension list".into());
            }
            for _ in 0..n {
                let name = c.name()?;
                let len = c.u32()? as usize;
                dims.push((name, len));
            }
        }
        c.skip_attributes()?;
        let mut vars = Vec::new();
        let tag = c.u32()?;
        let n = c.count(16)?;
        if !(tag == 0 && n == 0) {
            if tag != 0x0B {
                return Err("expected the variable list".into());
            }
            for _ in 0..n {
                let name = c.name()?;
                let ndims = c.count(4)?;
                let mut shape = Vec::with_capacity(ndims);
                let mut dim_names = Vec::with_capacity(ndims);
                for _ in 0..ndims {
                    let id = c.u32()? as usize;
                    let (dim, len) = dims.get(id).ok_or_else(|| {
                        format!("variable '{name}': dimension {id} is not defined")
                    })?;
                    shape.push(*len);
                    dim_names.push(dim.clone());
                }
                c.skip_attributes()?;
                let nc_type = c.u32()?;
                let size = type_size(nc_type)?;
                let vsize = c.u32()?;
                check_stored_size(&name, &shape, size, vsize)?;
                let begin = if offset64 {
                    c.u64()?
                } else {
                    u64::from(c.u32()?)
                };
                vars.push(Variable {
                    name,
                    dims: shape,
                    dim_names,
                    nc_type,
                    begin,
                });
            }
        }
        Ok(NetcdfFile { bytes, dims, vars })
    }

    /// Whether the file has a variable of this name.
    pub fn has(&self, name: &str) -> bool {
        self.vars.iter().any(|v| v.name == name)
    }

    /// A variable's dimensions, names and lengths, in its (C) order.
    pub fn shape(&self, name: &str) -> Result<Vec<(String, usize)>, NetcdfError> {
        let (v, _, _) = self.var(name)?;
        Ok(v.dim_names
            .iter()
            .cloned()
            .zip(v.dims.iter().copied())
            .collect())
    }

    /// The strides (in values) of a variable's dimensions named `order`, in
    /// that order, and their lengths, whatever order the file stores them in;
    /// a dimension the variable has beyond `order`, or one it lacks, is an
    /// error.
    pub fn strides<const N: usize>(
        &self,
        name: &str,
        order: [&str; N],
    ) -> Result<([usize; N], [usize; N]), NetcdfError> {
        let shape = self.shape(name)?;
        if shape.len() != N {
            return Err(format!(
                "variable '{name}': {} dimensions, expected {}",
                shape.len(),
                order.join(", ")
            ));
        }
        let (mut strides, mut lengths) = ([0usize; N], [0usize; N]);
        let mut stride = 1;
        for (dim, len) in shape.iter().rev() {
            let k = order.iter().position(|d| d == dim).ok_or_else(|| {
                format!(
                    "variable '{name}': dimension '{dim}', expected only {}",
                    order.join(", ")
                )
            })?;
            strides[k] = stride;
            lengths[k] = *len;
            stride *= len;
        }
        Ok((strides, lengths))
    }

    /// A dimension's length.
    pub fn dim(&self, name: &str) -> Option<usize> {
        self.dims.iter().find(|d| d.0 == name).map(|d| d.1)
    }

    fn var(&self, name: &str) -> Result<(&Variable, &'a [u8], usize), NetcdfError> {
        let v = self
            .vars
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| format!("no variable '{name}'"))?;
        if v.dims.contains(&0) && !v.dims.is_empty() {
            return Err(format!(
                "variable '{name}' is a record variable, which this reader does not read"
            ));
        }
        let count = v
            .dims
            .iter()
            .try_fold(1usize, |a, &d| a.checked_mul(d))
            .ok_or_else(|| format!("variable '{name}': too large"))?;
        let size = type_size(v.nc_type)?;
        let start =
            usize::try_from(v.begin).map_err(|_| format!("variable '{name}': offset too large"))?;
        let end = count
            .checked_mul(size)
            .and_then(|n| start.checked_add(n))
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("variable '{name}' runs past the end of the file"))?;
        Ok((v, &self.bytes[start..end], count))
    }

    /// A numeric variable's values, as f64, in the file's (C) order.
    pub fn f64s(&self, name: &str) -> Result<Vec<f64>, NetcdfError> {
        let (v, data, count) = self.var(name)?;
        let mut out = Vec::with_capacity(count);
        match v.nc_type {
            6 => out.extend(
                data.chunks_exact(8)
                    .map(|b| f64::from_be_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]])),
            ),
            5 => out.extend(
                data.chunks_exact(4)
                    .map(|b| f64::from(f32::from_be_bytes([b[0], b[1], b[2], b[3]]))),
            ),
            4 => out.extend(
                data.chunks_exact(4)
                    .map(|b| f64::from(i32::from_be_bytes([b[0], b[1], b[2], b[3]]))),
            ),
            3 => out.extend(
                data.chunks_exact(2)
                    .map(|b| f64::from(i16::from_be_bytes([b[0], b[1]]))),
            ),
            _ => return Err(format!("variable '{name}' is not numeric")),
        }
        Ok(out)
    }

    /// A character (or byte) variable's bytes, and its last dimension's length.
    pub fn chars(&self, name: &str) -> Result<(Vec<u8>, usize), NetcdfError> {
        let (v, data, _) = self.var(name)?;
        if v.nc_type > 2 {
            return Err(format!("variable '{name}' is not text"));
        }
        Ok((data.to_vec(), v.dims.last().copied().unwrap_or(1)))
    }
}
