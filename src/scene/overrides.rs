//! `--set dotted.key=value`: change any scene value before validation, so an
//! override is checked exactly like the file. Array elements are addressed by
//! index (`elements.0.divisions=8`); the value is read as TOML (`2`, `1.5e3`,
//! `"rk45"`, `[80, 120]`) and, failing that, as a bare string.

/// Why an override cannot be applied.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OverrideError {
    /// No `=` in the assignment.
    #[error("expected `dotted.key=value`")]
    NoValue,
    /// An empty segment in the key path (`a..b`, `.a`).
    #[error("`{path}` is not a dotted key path")]
    NotAPath {
        /// The key path as given.
        path: String,
    },
    /// A segment names a value that holds no keys.
    #[error("`{key}` is a {kind}, not a table or array")]
    NotATable {
        /// The segment.
        key: String,
        /// The TOML type it has.
        kind: &'static str,
    },
    /// A segment into an array is not a number.
    #[error("`{key}` is not an index into an array")]
    NotAnIndex {
        /// The segment.
        key: String,
    },
    /// An array index past the end.
    #[error("index {index} is out of range (the array has {len} entries)")]
    OutOfRange {
        /// The index.
        index: usize,
        /// The array's length.
        len: usize,
    },
}

/// Applies one override to the scene table; the error says what is wrong.
pub fn apply(table: &mut toml::Table, assignment: &str) -> Result<(), OverrideError> {
    let (path, text) = assignment.split_once('=').ok_or(OverrideError::NoValue)?;
    let keys: Vec<&str> = path.trim().split('.').collect();
    let not_a_path = || OverrideError::NotAPath { path: path.into() };
    if keys.iter().any(|k| k.is_empty()) {
        return Err(not_a_path());
    }
    let value = parse_value(text.trim());
    let (last, parents) = keys.split_last().ok_or_else(not_a_path)?;
    let mut here = TableOrArray::Table(table);
    for key in parents {
        here = here.child(key)?;
    }
    here.set(last, value)
}

fn parse_value(text: &str) -> toml::Value {
    format!("v = {text}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(text.to_string()))
}

enum TableOrArray<'a> {
    Table(&'a mut toml::Table),
    Array(&'a mut Vec<toml::Value>),
}

impl<'a> TableOrArray<'a> {
    fn child(self, key: &str) -> Result<TableOrArray<'a>, OverrideError> {
        let slot = match self {
            TableOrArray::Table(t) => t
                .entry(key.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new())),
            TableOrArray::Array(a) => index(a, key)?,
        };
        match slot {
            toml::Value::Table(t) => Ok(TableOrArray::Table(t)),
            toml::Value::Array(a) => Ok(TableOrArray::Array(a)),
            other => Err(OverrideError::NotATable {
                key: key.into(),
                kind: other.type_str(),
            }),
        }
    }

    fn set(self, key: &str, value: toml::Value) -> Result<(), OverrideError> {
        match self {
            TableOrArray::Table(t) => {
                t.insert(key.to_string(), value);
            }
            TableOrArray::Array(a) => *index(a, key)? = value,
        }
        Ok(())
    }
}

fn index<'a>(
    array: &'a mut [toml::Value],
    key: &str,
) -> Result<&'a mut toml::Value, OverrideError> {
    let len = array.len();
    let index: usize = key
        .parse()
        .map_err(|_| OverrideError::NotAnIndex { key: key.into() })?;
    array
        .get_mut(index)
        .ok_or(OverrideError::OutOfRange { index, len })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_keys_and_array_entries() {
        let mut t: toml::Table = "a = { b = 1 }\nlist = [{ x = 1 }, { x = 2 }]"
            .parse()
            .unwrap();
        apply(&mut t, "a.b=2.5").unwrap();
        apply(&mut t, "list.1.x=7").unwrap();
        apply(&mut t, "name=rk45").unwrap();
        assert_eq!(t["a"]["b"].as_float(), Some(2.5));
        assert_eq!(t["list"][1]["x"].as_integer(), Some(7));
        assert_eq!(t["name"].as_str(), Some("rk45"));
    }

    #[test]
    fn reports_bad_paths() {
        let t: toml::Table = "a = 1\nlist = [1]".parse().unwrap();
        let e = |s| apply(&mut t.clone(), s).unwrap_err();
        assert_eq!(
            e("a.b=1"),
            OverrideError::NotATable {
                key: "a".into(),
                kind: "integer"
            }
        );
        assert_eq!(
            e("list.5=1"),
            OverrideError::OutOfRange { index: 5, len: 1 }
        );
        assert_eq!(
            e("list.x=1").to_string(),
            "`x` is not an index into an array"
        );
        assert!(e("novalue").to_string().contains("dotted.key=value"));
        assert!(e("a..b=1").to_string().contains("not a dotted key path"));
    }
}
