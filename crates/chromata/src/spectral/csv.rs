//! Spectral CSV files: a wavelength column (nm) and one or more value columns, an optional
//! header row. Used for the CIE tables compiled into the library and for users' own files; a
//! malformed file is an error naming the file, the line and the problem.

use crate::error::{Error, Result};
use std::path::Path;

/// A table of spectra on one grid: `values` is row-major `(names.len(), wavelengths.len())`.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectralTable {
    /// The column names (one per spectrum).
    pub names: Vec<String>,
    /// The wavelengths, nm, increasing.
    pub wavelengths: Vec<f64>,
    /// The values, one row of `wavelengths.len()` per name.
    pub values: Vec<f64>,
}

impl SpectralTable {
    /// The values of one named column.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let n = self.wavelengths.len();
        self.names.iter().position(|c| c == name).map(|i| &self.values[i * n..(i + 1) * n])
    }
}

/// The fields of a line: separated by ";" or tabs, where a decimal comma is allowed ("0,25", as
/// spreadsheets write numbers in many locales), else by ",", else by blanks.
fn split_fields(line: &str) -> Vec<std::borrow::Cow<'_, str>> {
    let (fields, decimal_comma): (Vec<&str>, bool) = if line.contains(';') {
        (line.split(';').collect(), true)
    } else if line.contains('\t') {
        (line.split('\t').collect(), true)
    } else if line.contains(',') {
        (line.split(',').collect(), false)
    } else {
        (line.split_whitespace().collect(), false)
    };
    fields
        .into_iter()
        .map(|f| {
            let f = f.trim().trim_matches('"').trim();
            if decimal_comma && f.matches(',').count() == 1 && !f.contains('.') {
                f.replace(',', ".").into()
            } else {
                f.into()
            }
        })
        .collect()
}

/// The rows of a small numeric table compiled into the crate (a header line, then `N`
/// comma-separated numbers per line); panics on a malformed table, which the tests would catch.
pub fn embedded_rows<const N: usize>(text: &str) -> Vec<[f64; N]> {
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().expect("embedded table is well formed")).collect();
            std::array::from_fn(|i| v[i])
        })
        .collect()
}

/// Most value columns a row may have: far more than any spectral table, few enough that a
/// hostile one-line file is refused before it costs memory.
pub const MAX_COLUMNS: usize = 100_000;

/// Largest file `read` accepts, in bytes; larger ones are refused before they are read.
pub const MAX_FILE_BYTES: u64 = 1 << 30;

/// Parses CSV text; `origin` names the file in error messages.
pub fn parse(text: &str, origin: &str) -> Result<SpectralTable> {
    parse_reader(text.as_bytes(), origin)
}

/// Parses CSV from a reader, line by line: memory is the values (8 bytes each) and one line.
pub fn parse_reader<R: std::io::BufRead>(mut reader: R, origin: &str) -> Result<SpectralTable> {
    let err = |line: usize, problem: String| Error::Parse { path: origin.to_string(), line, problem };
    let mut names: Option<Vec<String>> = None;
    let mut wavelengths = Vec::new();
    // Row-major while reading (one growing buffer), column-major at the end.
    let mut rows: Vec<f64> = Vec::new();
    let mut width = 0usize;
    let mut raw = String::new();
    let mut lineno = 0usize;
    loop {
        raw.clear();
        lineno += 1;
        let n = read_line_limited(&mut reader, &mut raw).map_err(|e| err(lineno, e))?;
        if n == 0 {
            break;
        }
        let line = raw.trim_start_matches('\u{feff}').trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields = split_fields(line);
        if fields.len() > MAX_COLUMNS + 1 {
            return Err(err(
                lineno,
                format!("{} fields; at most {} value columns are read", fields.len(), MAX_COLUMNS),
            ));
        }
        let first_data = wavelengths.is_empty();
        if first_data && names.is_none() && fields.first().is_some_and(|f| f.parse::<f64>().is_err()) {
            if fields.len() < 2 {
                return Err(err(lineno, "the header needs a wavelength column and at least one value column".into()));
            }
            names = Some(fields[1..].iter().map(|s| s.to_string()).collect());
            width = fields.len();
            continue;
        }
        if width == 0 {
            width = fields.len();
        }
        if fields.len() < 2 {
            return Err(err(
                lineno,
                format!("expected a wavelength and at least one value, found {} field", fields.len()),
            ));
        }
        if fields.len() != width {
            return Err(err(
                lineno,
                format!("expected {width} fields like the rows above, found {} (ragged rows)", fields.len()),
            ));
        }
        let start = rows.len();
        rows.try_reserve(width - 1).map_err(|_| err(lineno, "out of memory for the values".into()))?;
        for (col, f) in fields.iter().enumerate() {
            let v = f.parse::<f64>().map_err(|_| err(lineno, format!("column {}: {f:?} is not a number", col + 1)))?;
            if col == 0 {
                if !v.is_finite() {
                    return Err(err(lineno, format!("wavelength {v} is not finite")));
                }
                // Increasing, or decreasing throughout (as the first two rows say; reversed at
                // the end).
                if let Some(&prev) = wavelengths.last() {
                    let decreasing = wavelengths.len() >= 2 && wavelengths[1] < wavelengths[0];
                    let ok = if wavelengths.len() == 1 {
                        v != prev
                    } else if decreasing {
                        v < prev
                    } else {
                        v > prev
                    };
                    if !ok {
                        let order = if decreasing { "decrease" } else { "increase" };
                        return Err(err(
                            lineno,
                            format!("wavelength {v} does not {order} (the row before has {prev})"),
                        ));
                    }
                }
                wavelengths.push(v);
            } else {
                rows.push(v);
            }
        }
        debug_assert_eq!(rows.len() - start, width - 1);
    }
    if wavelengths.is_empty() {
        return Err(Error::File {
            path: origin.to_string(),
            problem: "no data rows (the file is empty or has only a header)".into(),
        });
    }
    let names = names.unwrap_or_else(|| (1..width).map(|i| format!("value{i}")).collect());
    let (n, cols) = (wavelengths.len(), width - 1);
    // Long to short: reversed here, and the rows read backwards below (no copy of them).
    let descending = n >= 2 && wavelengths[1] < wavelengths[0];
    if descending {
        wavelengths.reverse();
    }
    let row = |j: usize| if descending { n - 1 - j } else { j };
    let mut values = Vec::new();
    values
        .try_reserve_exact(rows.len())
        .map_err(|_| Error::File { path: origin.to_string(), problem: "out of memory for the values".into() })?;
    for c in 0..cols {
        values.extend((0..n).map(|j| rows[row(j) * cols + c]));
    }
    Ok(SpectralTable { names, wavelengths, values })
}

/// Longest line read, in bytes: a row of `MAX_COLUMNS` numbers of up to 40 characters.
const MAX_LINE_BYTES: u64 = 40 * MAX_COLUMNS as u64;

/// Reads one line into `buf` (appending), refusing lines longer than `MAX_LINE_BYTES` and
/// text that is not UTF-8. Returns the bytes read (0 at the end).
fn read_line_limited<R: std::io::BufRead>(reader: &mut R, buf: &mut String) -> std::result::Result<usize, String> {
    use std::io::Read;
    let mut bytes = Vec::new();
    let n = std::io::BufRead::read_until(&mut reader.by_ref().take(MAX_LINE_BYTES + 1), b'\n', &mut bytes)
        .map_err(|e| format!("cannot read ({e})"))?;
    if n as u64 > MAX_LINE_BYTES {
        return Err(format!("a line of more than {MAX_LINE_BYTES} bytes; this is not a spectral table"));
    }
    let text = std::str::from_utf8(&bytes).map_err(|e| format!("not UTF-8 text ({e})"))?;
    buf.push_str(text);
    Ok(n)
}

/// Reads and parses a spectral CSV file (at most `MAX_FILE_BYTES`).
pub fn read(path: &Path) -> Result<SpectralTable> {
    let file = crate::files::open_regular_file(path)?;
    let len = file.metadata().map_err(|e| Error::io(path, &e))?.len();
    if len > MAX_FILE_BYTES {
        return Err(Error::file(
            path,
            format!("{len} bytes; spectral CSV files of at most {MAX_FILE_BYTES} bytes are read"),
        ));
    }
    parse_reader(std::io::BufReader::new(file), &path.display().to_string())
}

/// Formats a table as CSV with a header row; floats in their shortest exact form.
pub fn format(table: &SpectralTable) -> String {
    let n = table.wavelengths.len();
    let mut out = String::from("wavelength_nm");
    for name in &table.names {
        out.push(',');
        if name.contains(',') || name.contains('"') {
            out.push_str(&format!("\"{}\"", name.replace('"', "")));
        } else {
            out.push_str(name);
        }
    }
    out.push('\n');
    for (j, w) in table.wavelengths.iter().enumerate() {
        out.push_str(&w.to_string());
        for c in 0..table.names.len() {
            out.push(',');
            out.push_str(&table.values[c * n + j].to_string());
        }
        out.push('\n');
    }
    out
}

#[cfg(feature = "fs")]
/// Writes `bytes` to `path` atomically (see `atomic`), refusing to replace an existing file
/// unless `overwrite`.
pub fn write_atomic(path: &Path, bytes: &[u8], overwrite: bool) -> Result<()> {
    crate::files::write_bytes(path, bytes, overwrite, "pass overwrite=True")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_with_and_without_header() {
        let t = parse("wavelength,a,b\n400,1,2\n410,3,4\n", "x.csv").unwrap();
        assert_eq!(t.names, vec!["a", "b"]);
        assert_eq!(t.wavelengths, vec![400.0, 410.0]);
        assert_eq!(t.values, vec![1.0, 3.0, 2.0, 4.0]);
        let t = parse("400 0.5\n410 0.25\n", "y.txt").unwrap();
        assert_eq!(t.values, vec![0.5, 0.25]);
    }

    #[test]
    fn spreadsheet_exports_and_descending_wavelengths() {
        // Semicolons or tabs with decimal commas (a spreadsheet in a comma-decimal locale), or
        // with decimal points; a header row; a byte-order mark and CRLF line ends.
        let expected = SpectralTable {
            names: vec!["a".into(), "b".into()],
            wavelengths: vec![400.0, 410.5],
            values: vec![0.25, 3.0, 1.5, 4.0],
        };
        for text in [
            "\u{feff}nm;a;b\r\n400;0,25;1,5\r\n410,5;3;4\r\n",
            "nm\ta\tb\n400\t0,25\t1,5\n410,5\t3\t4\n",
            "nm;a;b\n400;0.25;1.5\n410.5;3;4\n",
            "nm,a,b\n400,0.25,1.5\n410.5,3,4\n",
        ] {
            assert_eq!(parse(text, "s.csv").unwrap(), expected, "{text:?}");
        }
        // Wavelengths listed from long to short are the same table.
        assert_eq!(parse("nm,a,b\n410.5,3,4\n400,0.25,1.5\n", "d.csv").unwrap(), expected);
    }

    #[test]
    fn malformed_files_name_line_and_problem() {
        let cases = [
            ("", "no data rows"),
            ("w,a\n", "no data rows"),
            ("400,1\n410,x\n", "line 2: column 2: \"x\" is not a number"),
            ("400,1\n400,2\n", "line 2: wavelength 400 does not increase"),
            ("400,1\n410,2\n405,3\n", "line 3: wavelength 405 does not increase"),
            ("410,1\n400,2\n405,3\n", "line 3: wavelength 405 does not decrease"),
            ("400;1,5;2\n410;x;3\n", "line 2: column 2: \"x\" is not a number"),
            ("400,1,2\n410,2\n", "line 2: expected 3 fields"),
        ];
        for (text, expected) in cases {
            let msg = parse(text, "bad.csv").unwrap_err().to_string();
            assert!(msg.starts_with("bad.csv: ") && msg.contains(expected), "{msg}");
        }
    }

    #[test]
    fn format_round_trips_exactly() {
        let t = SpectralTable {
            names: vec!["r".into()],
            wavelengths: vec![380.0, 385.5],
            values: vec![0.1 + 0.2, 1.0 / 3.0],
        };
        assert_eq!(parse(&format(&t), "t").unwrap(), t);
    }
}
