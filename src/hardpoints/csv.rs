//! Hardpoint tables in and out: `name,x,y,z`, one point a row, the way
//! OptimumK- and Lotus-style point tables are exported (RFC 4180 CSV: a
//! header row, fields separated by commas — or semicolons or tabs, as
//! spreadsheets in some locales write them — optionally in double quotes).
//! Names are the scene keys (`lca_front`, `lca_front_m`), Adams' (`hpl_…`)
//! or the descriptive aliases of [`super::stem_of`]. Two scalar rows are
//! read too: `tire_radius` and `tire_width`, the value in the x column.
//! Lines starting with `#` and blank lines are skipped. The frame and unit
//! are not in the file: the user says them (`--frame`, `--units`).

use super::frame::{Frame, Units};
use super::{ImportError, SourceTable, fmt_trim};

/// The fields of one line split at `sep`, `"…"` kept whole (quotes
/// removed, `""` inside as `"`), trimmed.
fn fields(line: &str, sep: char) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            c if c == sep && !quoted => out.push(std::mem::take(&mut cur).trim().to_string()),
            c => cur.push(c),
        }
    }
    out.push(cur.trim().to_string());
    out
}

/// Reads a `name,x,y,z` table named `file`.
pub fn read(file: &str, text: &str) -> Result<SourceTable, ImportError> {
    let err = |line: usize, field: &str, problem: String| {
        ImportError::new(file, Some(line), field, problem)
    };
    let mut table = SourceTable::new(file);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_start_matches('\u{feff}').trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((hn, head)) = lines.next() else {
        return Err(ImportError::new(
            file,
            None,
            "",
            "the file is empty: expected a header `name,x,y,z` and one row per point",
        ));
    };
    let sep = [',', ';', '\t']
        .into_iter()
        .max_by_key(|s| head.matches(*s).count())
        .unwrap_or(',');
    let cols: Vec<String> = fields(head, sep)
        .iter()
        .map(|c| c.to_ascii_lowercase())
        .collect();
    let find = |names: &[&str]| {
        cols.iter().position(|c| {
            let c = c.split(['(', '[', ' ']).next().unwrap_or("");
            names.contains(&c)
        })
    };
    let axis = |a: &str| {
        let names = [
            a.to_string(),
            format!("{a}_m"),
            format!("{a}_mm"),
            format!("{a}_in"),
            format!("{a}_value"),
        ];
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        find(&refs)
    };
    let (Some(ni), Some(xi), Some(yi), Some(zi)) = (
        find(&["name", "point", "hardpoint", "hardpoint_name"]),
        axis("x"),
        axis("y"),
        axis("z"),
    ) else {
        return Err(err(
            hn,
            "header",
            format!("`{head}` is not the header `name,x,y,z` (columns name, x, y, z in any order)"),
        ));
    };
    let mut rows = 0;
    for (n, line) in lines {
        let f = fields(line, sep);
        let name = f.get(ni).cloned().unwrap_or_default();
        if name.is_empty() {
            return Err(err(n, "name", format!("`{line}` has no point name")));
        }
        let num = |i: usize, col: &str| -> Result<f64, ImportError> {
            let v = f.get(i).map(String::as_str).unwrap_or("");
            if v.is_empty() {
                return Err(err(
                    n,
                    &format!("{name} {col}"),
                    "is empty: expected a number".into(),
                ));
            }
            v.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    err(
                        n,
                        &format!("{name} {col}"),
                        format!("`{v}` is not a number"),
                    )
                })
        };
        let lower = name.to_ascii_lowercase();
        let scalar = match lower.trim_end_matches("_m") {
            "tire_radius" | "tyre_radius" => Some(&mut table.tire_radius),
            "tire_width" | "tyre_width" => Some(&mut table.tire_width),
            _ => None,
        };
        if let Some(slot) = scalar {
            let v = num(xi, "x")?;
            if let Some((_, old)) = slot {
                return Err(err(
                    n,
                    &name,
                    format!("is given twice: here and on line {old}"),
                ));
            }
            *slot = Some((v, n));
            continue;
        }
        let xyz = [num(xi, "x")?, num(yi, "y")?, num(zi, "z")?];
        rows += 1;
        table.add(&name, n, xyz)?;
    }
    if rows == 0 {
        return Err(ImportError::new(
            file,
            None,
            "",
            "no point rows below the header `name,x,y,z`",
        ));
    }
    Ok(table)
}

/// A `name,x,y,z` table of `points` (`(stem, ISO 8855 m)`) in `frame` and
/// `units`, with `tire_radius` and `tire_width` rows when given.
pub fn write(
    points: &[(&str, [f64; 3])],
    frame: Frame,
    units: Units,
    tire: Option<(f64, f64)>,
) -> String {
    let d = units.decimals();
    let mut s = String::from("name,x,y,z\n");
    for (stem, p) in points {
        let q = frame.from_iso(*p, units);
        s.push_str(&format!(
            "{stem},{},{},{}\n",
            fmt_trim(q[0], d),
            fmt_trim(q[1], d),
            fmt_trim(q[2], d)
        ));
    }
    if let Some((r, w)) = tire {
        s.push_str(&format!(
            "tire_radius,{},,\n",
            fmt_trim(units.from_metres(r), d)
        ));
        s.push_str(&format!(
            "tire_width,{},,\n",
            fmt_trim(units.from_metres(w), d)
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_rows_in_any_column_order_and_separator() {
        let t = read("t.csv", "# from a spreadsheet\nName;Z;X;Y\nlca_front_m;150;-200;-400\n\"Wheel Centre\";316;0;-780\ntire_radius;;316;\n").unwrap();
        assert_eq!(t.points["lca_front"].0.xyz, [-200.0, -400.0, 150.0]);
        assert_eq!(t.points["wheel_center"].0.line, 4);
        assert_eq!(t.tire_radius, Some((316.0, 5)));
    }

    #[test]
    fn bad_rows_name_the_line() {
        let e = read("t.csv", "name,x,y,z\nlca_front,1,two,3\n")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "t.csv: line 2: lca_front y: `two` is not a number");
        let e = read("t.csv", "name,x,y,z\nlca_front,1,2\n")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "t.csv: line 2: lca_front z: is empty: expected a number");
        let e = read("t.csv", "a,b,c\n").unwrap_err().to_string();
        assert!(e.contains("line 1: header"), "{e}");
        let e = read("t.csv", "").unwrap_err().to_string();
        assert!(e.contains("empty"), "{e}");
    }

    #[test]
    fn written_tables_read_back() {
        let text = write(
            &[("lca_front", [0.2, 0.4, 0.15])],
            Frame::ADAMS,
            Units::Mm,
            Some((0.316, 0.205)),
        );
        assert_eq!(
            text,
            "name,x,y,z\nlca_front,-200.0,-400.0,150.0\ntire_radius,316.0,,\ntire_width,205.0,,\n"
        );
        let t = read("w.csv", &text).unwrap();
        assert_eq!(t.points["lca_front"].0.xyz, [-200.0, -400.0, 150.0]);
        assert_eq!(t.tire_width, Some((205.0, 4)));
    }
}
