//! Adams/Car subsystem files (`.sub`) in and out: the `[UNITS]` block's
//! `LENGTH` and the `[HARDPOINT]` table of the TeimOrbit property-file
//! format the Adams/Car documentation describes (MSC Software, "Adams/Car:
//! property files"; the same layout as `.tir` and `.spr` files): `$` starts a
//! comment, `[BLOCK]` opens a block, `NAME = value` sets a key, `{col …}` is
//! a table's header and the rows below it are whitespace-separated, strings
//! in single quotes. A hardpoint row is
//! `'lca_front'  'left/right'  -200.0  -400.0  150.0` (name, symmetry, x, y,
//! z), in Adams' global frame: x rearward, y right, z up, in `LENGTH` units.
//! A `left/right` row gives the left point (y < 0). The `[PARAMETER]` table
//! `{parameter_name symmetry type value}` is read for the static
//! `camber_angle` and `toe_angle` (in `[UNITS] ANGLE`, degrees by default),
//! from which the template builds the spin axis. Other blocks are skipped.

use super::frame::{Frame, Units};
use super::{ImportError, SourceTable, fmt_trim};

/// The tokens of a line: whitespace-separated, `'…'` and `"…"` kept whole
/// (quotes removed); an unquoted `$` ends the line.
fn tokens(line: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut chars = line.chars().peekable();
    while let Some(&c) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
        } else if c == '$' {
            break;
        } else if c == '\'' || c == '"' {
            chars.next();
            let mut s = String::new();
            loop {
                match chars.next() {
                    Some(q) if q == c => break,
                    Some(x) => s.push(x),
                    None => return Err(format!("a string opened with {c} is not closed")),
                }
            }
            out.push(s);
        } else {
            let mut s = String::new();
            while let Some(&x) = chars.peek() {
                if x.is_whitespace() || x == '$' {
                    break;
                }
                s.push(x);
                chars.next();
            }
            out.push(s);
        }
    }
    Ok(out)
}

/// Reads the hardpoints of Adams subsystem text named `file`. The units are
/// those of `[UNITS] LENGTH` (`None` when the file has none).
pub fn read(file: &str, text: &str) -> Result<SourceTable, ImportError> {
    let err = |line: usize, field: &str, problem: String| {
        ImportError::new(file, Some(line), field, problem)
    };
    let mut table = SourceTable::new(file);
    let mut block = String::new();
    let mut header: Option<Vec<String>> = None;
    let mut hardpoint_blocks = 0;
    let mut parameter_header: Option<Vec<String>> = None;
    let mut degrees_per_unit = 1.0;
    let mut camber: Option<(f64, usize)> = None;
    let mut toe = None;
    let mut rows = 0;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.trim_start_matches('\u{feff}').trim();
        if line.is_empty() || line.starts_with('$') || line.starts_with('!') {
            continue;
        }
        if line.starts_with('[') {
            let Some(end) = line.find(']') else {
                return Err(err(
                    n,
                    "",
                    format!("`{line}`: a block name needs its closing ]"),
                ));
            };
            block = line[1..end].trim().to_ascii_uppercase();
            header = None;
            if block == "HARDPOINT" {
                hardpoint_blocks += 1;
            }
            continue;
        }
        if line.starts_with('(') {
            // a sub-block: its keys and tables belong to no block we read
            header = None;
            block = format!("{block}{line}");
            continue;
        }
        match block.as_str() {
            "UNITS" => {
                if let Some((k, v)) = line.split_once('=')
                    && k.trim().eq_ignore_ascii_case("LENGTH")
                {
                    let v = v.split('$').next().unwrap_or("").trim();
                    let units = Units::parse(v).map_err(|p| {
                        err(
                            n,
                            "[UNITS] LENGTH",
                            format!("{p} (Adams: 'mm', 'meter', 'cm', 'inch', 'foot')"),
                        )
                    })?;
                    table.units = Some(units);
                }
                if let Some((k, v)) = line.split_once('=')
                    && k.trim().eq_ignore_ascii_case("ANGLE")
                {
                    let v = v
                        .split('$')
                        .next()
                        .unwrap_or("")
                        .trim()
                        .trim_matches(['\'', '"']);
                    degrees_per_unit = match v.to_ascii_lowercase().as_str() {
                        "degrees" | "degree" | "deg" => 1.0,
                        "radians" | "radian" | "rad" => 180.0 / std::f64::consts::PI,
                        _ => {
                            return Err(err(
                                n,
                                "[UNITS] ANGLE",
                                format!(
                                    "`{v}` is not an angle unit: expected 'degrees' or 'radians'"
                                ),
                            ));
                        }
                    };
                }
            }
            "PARAMETER" => {
                if line.starts_with('{') {
                    let inner = line.trim_start_matches('{').trim_end_matches('}');
                    parameter_header = Some(
                        inner
                            .split_whitespace()
                            .map(|c| c.to_ascii_lowercase())
                            .collect::<Vec<_>>(),
                    );
                    continue;
                }
                let Some(cols) = &parameter_header else {
                    continue;
                };
                let (Some(ni), Some(vi)) = (
                    cols.iter().position(|c| c == "parameter_name"),
                    cols.iter().position(|c| c == "value"),
                ) else {
                    continue;
                };
                let t = tokens(line).map_err(|p| err(n, "[PARAMETER]", p))?;
                let (Some(name), Some(value)) = (t.get(ni), t.get(vi)) else {
                    continue;
                };
                let lower = name.to_ascii_lowercase();
                let stem = ["pvl_", "pvs_", "pvr_"]
                    .iter()
                    .find_map(|p| lower.strip_prefix(p))
                    .unwrap_or(&lower);
                let slot = match stem {
                    "camber_angle" => &mut camber,
                    "toe_angle" => &mut toe,
                    _ => continue,
                };
                let v = value
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        err(
                            n,
                            &format!("[PARAMETER] {name}"),
                            format!("`{value}` is not a number"),
                        )
                    })?;
                *slot = Some((v, n));
            }
            "HARDPOINT" => {
                if line.starts_with('{') {
                    let inner = line.trim_start_matches('{').trim_end_matches('}');
                    let cols: Vec<String> = inner
                        .split_whitespace()
                        .map(|c| c.to_ascii_lowercase())
                        .collect();
                    for needed in ["hardpoint_name", "x_value", "y_value", "z_value"] {
                        if !cols.iter().any(|c| c == needed) {
                            return Err(err(
                                n,
                                "[HARDPOINT]",
                                format!(
                                    "the table header `{line}` has no `{needed}` column: expected {{hardpoint_name symmetry x_value y_value z_value}}"
                                ),
                            ));
                        }
                    }
                    header = Some(cols);
                    continue;
                }
                let Some(cols) = &header else {
                    return Err(err(
                        n,
                        "[HARDPOINT]",
                        format!(
                            "`{line}` comes before the table header {{hardpoint_name symmetry x_value y_value z_value}}"
                        ),
                    ));
                };
                let t = tokens(line).map_err(|p| err(n, "[HARDPOINT]", p))?;
                if t.is_empty() {
                    continue;
                }
                if t.len() != cols.len() {
                    return Err(err(
                        n,
                        &format!("[HARDPOINT] {}", t[0]),
                        format!(
                            "{} values where the header has {} columns ({})",
                            t.len(),
                            cols.len(),
                            cols.join(" ")
                        ),
                    ));
                }
                let col = |name: &str| cols.iter().position(|c| c == name).unwrap_or(0);
                let name = &t[col("hardpoint_name")];
                let mut xyz = [0.0; 3];
                for (k, c) in ["x_value", "y_value", "z_value"].iter().enumerate() {
                    let v = &t[col(c)];
                    xyz[k] = v
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| {
                            err(n, &format!("{name} {c}"), format!("`{v}` is not a number"))
                        })?;
                }
                if let Some(s) = cols.iter().position(|c| c == "symmetry") {
                    let sym = t[s].to_ascii_lowercase();
                    if sym != "left/right" && sym != "single" {
                        return Err(err(
                            n,
                            &format!("{name} symmetry"),
                            format!(
                                "`{}` is not a symmetry: expected 'left/right' or 'single'",
                                t[s]
                            ),
                        ));
                    }
                }
                rows += 1;
                table.add(name, n, xyz)?;
            }
            _ => {}
        }
    }
    if hardpoint_blocks == 0 {
        return Err(ImportError::new(
            file,
            None,
            "[HARDPOINT]",
            "no [HARDPOINT] block: an Adams/Car subsystem (.sub) lists its points in one, under {hardpoint_name symmetry x_value y_value z_value}",
        ));
    }
    if rows == 0 {
        return Err(ImportError::new(
            file,
            None,
            "[HARDPOINT]",
            "the block has no rows",
        ));
    }
    table.camber_deg = camber.map(|(v, l)| (v * degrees_per_unit, l));
    table.toe_deg = toe.map(|(v, l)| (v * degrees_per_unit, l));
    Ok(table)
}

/// An Adams subsystem text with the points `(stem, ISO 8855 m)` as a
/// `[HARDPOINT]` table in Adams' frame (x rearward, y right, z up) and
/// `units`, the left side (`left/right` symmetry), and the static camber and
/// toe (degrees, SAE signs) as `[PARAMETER]` `camber_angle`, `toe_angle`. `source` and `notes` go
/// into the header comments.
pub fn write(
    points: &[(&str, [f64; 3])],
    units: Units,
    alignment_deg: Option<[f64; 2]>,
    source: &str,
    notes: &[String],
) -> String {
    let rule = |name: &str| format!("${name:->79}\n");
    let mut s = String::new();
    s.push_str(&rule("MDI_HEADER"));
    s.push_str(
        "[MDI_HEADER]\n FILE_TYPE  =  'sub'\n FILE_VERSION  =  4.0\n FILE_FORMAT  =  'ASCII'\n",
    );
    s.push_str("(COMMENTS)\n{comment_string}\n");
    s.push_str(&format!(
        "'hardpoints of {} written by wishbone export adams (the left corner; Adams frame: x rearward, y right, z up; the ground at z = 0)'\n",
        source.replace(|c: char| c == '\'' || c.is_control(), "")
    ));
    for n in notes {
        s.push_str(&format!("$ {n}\n"));
    }
    s.push_str(&rule("UNITS"));
    s.push_str(&format!(
        "[UNITS]\n LENGTH  =  '{}'\n ANGLE  =  'degrees'\n FORCE  =  'newton'\n MASS  =  'kg'\n TIME  =  'second'\n",
        units.adams_name()
    ));
    s.push_str(&rule("HARDPOINT"));
    s.push_str("[HARDPOINT]\n");
    s.push_str(&format!(
        "{{{:<24}{:<16}{:>18}{:>18}{:>18}}}\n",
        "hardpoint_name", "symmetry", "x_value", "y_value", "z_value"
    ));
    let d = units.decimals();
    for (stem, p) in points {
        let a = Frame::ADAMS.from_iso(*p, units);
        s.push_str(&format!(
            " {:<24}{:<16}{:>18}{:>18}{:>18}\n",
            format!("'{stem}'"),
            "'left/right'",
            fmt_trim(a[0], d),
            fmt_trim(a[1], d),
            fmt_trim(a[2], d)
        ));
    }
    if let Some([camber, toe]) = alignment_deg {
        s.push_str(&rule("PARAMETER"));
        s.push_str("[PARAMETER]\n");
        s.push_str(&format!(
            "{{{:<24}{:<16}{:>8}{:>18}}}\n",
            "parameter_name", "symmetry", "type", "value"
        ));
        for (name, v) in [("camber_angle", camber), ("toe_angle", toe)] {
            s.push_str(&format!(
                " {:<24}{:<16}{:>8}{:>18}\n",
                format!("'{name}'"),
                "'left/right'",
                "'real'",
                fmt_trim(v, 10)
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUB: &str = "\
$-----------------------------------------------------------------MDI_HEADER
[MDI_HEADER]
 FILE_TYPE  =  'sub'
$----------------------------------------------------------------------UNITS
[UNITS]
 LENGTH  =  'mm'
 ANGLE  =  'degrees'
$------------------------------------------------------------------HARDPOINT
[HARDPOINT]
{hardpoint_name      symmetry       x_value     y_value     z_value}
 'hpl_lca_front'     'left/right'   -200.0      -400.0      150.0
 lca_rear            'left/right'   180.0       -380.0      165.0  $ a comment
 'drive_shaft_inr'   'left/right'   0.0         -200.0      300.0
[PARAMETER]
{parameter_name symmetry type value}
 'camber_angle' 'left/right' 'real' 0.0
";

    #[test]
    fn reads_units_and_points() {
        let t = read("f.sub", SUB).unwrap();
        assert_eq!(t.units, Some(Units::Mm));
        let (p, _) = &t.points["lca_front"];
        assert_eq!((p.line, p.xyz), (11, [-200.0, -400.0, 150.0]));
        assert_eq!(t.points["lca_rear"].0.xyz, [180.0, -380.0, 165.0]);
        assert_eq!(t.ignored, ["drive_shaft_inr"]);
    }

    #[test]
    fn windows_line_ends_and_a_byte_order_mark_read_the_same() {
        let crlf = format!("\u{feff}{}", SUB.replace('\n', "\r\n"));
        let t = read("f.sub", &crlf).unwrap();
        assert_eq!(t.units, Some(Units::Mm));
        assert_eq!(t.points["lca_rear"].0.xyz, [180.0, -380.0, 165.0]);
        assert_eq!(t.camber_deg, Some((0.0, 16)));
    }

    #[test]
    fn bad_input_names_the_line_and_field() {
        let bad = SUB.replace("150.0", "1x0.0");
        let e = read("f.sub", &bad).unwrap_err().to_string();
        assert_eq!(
            e,
            "f.sub: line 11: hpl_lca_front z_value: `1x0.0` is not a number"
        );
        let e = read("f.sub", &SUB.replace("'mm'", "'furlong'"))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("f.sub: line 6: [UNITS] LENGTH: `furlong` is not a length unit"),
            "{e}"
        );
        let e = read("f.sub", &SUB.replace("[HARDPOINT]", "[HARDPOINTS]"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("no [HARDPOINT] block"), "{e}");
        let e = read("f.sub", &SUB.replace(" lca_rear ", " hpl_lca_front "))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("f.sub: line 12: hpl_lca_front: `lca_front` is given twice"),
            "{e}"
        );
        let e = read("f.sub", &SUB.replace("180.0       -380.0", "180.0"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("line 12") && e.contains("4 values where the header has 5"),
            "{e}"
        );
    }

    #[test]
    fn written_points_read_back() {
        let pts = [
            ("lca_front", [0.2, 0.4, 0.15]),
            ("wheel_center", [0.0, 0.78, 0.316]),
        ];
        let text = write(&pts, Units::Mm, Some([-1.25, 0.1]), "x.toml", &[]);
        let t = read("w.sub", &text).unwrap();
        assert_eq!(t.camber_deg.map(|c| c.0), Some(-1.25));
        assert_eq!(t.toe_deg.map(|c| c.0), Some(0.1));
        assert_eq!(t.units, Some(Units::Mm));
        assert_eq!(t.points["lca_front"].0.xyz, [-200.0, -400.0, 150.0]);
        assert_eq!(t.points["wheel_center"].0.xyz, [0.0, -780.0, 316.0]);
    }
}
