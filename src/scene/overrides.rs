//! `--set dotted.key=value`: change any scene value before validation, so an
//! override is checked exactly like the file. Array elements are addressed by
//! index (`elements.0.divisions=8`); the value is read as TOML (`2`, `1.5e3`,
//! `"rk45"`, `[80, 120]`) and, failing that, as a bare string.

/// Applies one override to the scene table; the error says what is wrong.
pub fn apply(table: &mut toml::Table, assignment: &str) -> Result<(), String> {
    let (path, text) = assignment
        .split_once('=')
        .ok_or("expected `dotted.key=value`")?;
    let keys: Vec<&str> = path.trim().split('.').collect();
    if keys.iter().any(|k| k.is_empty()) {
        return Err(format!("`{path}` is not a dotted key path"));
    }
    let value = parse_value(text.trim());
    let (last, parents) = keys.split_last().expect("split gives at least one key");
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
    fn child(self, key: &str) -> Result<TableOrArray<'a>, String> {
        let slot = match self {
            TableOrArray::Table(t) => t
                .entry(key.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new())),
            TableOrArray::Array(a) => index(a, key)?,
        };
        match slot {
            toml::Value::Table(t) => Ok(TableOrArray::Table(t)),
            toml::Value::Array(a) => Ok(TableOrArray::Array(a)),
            other => Err(format!(
                "`{key}` is a {}, not a table or array",
                other.type_str()
            )),
        }
    }

    fn set(self, key: &str, value: toml::Value) -> Result<(), String> {
        match self {
            TableOrArray::Table(t) => {
                t.insert(key.to_string(), value);
            }
            TableOrArray::Array(a) => *index(a, key)? = value,
        }
        Ok(())
    }
}

fn index<'a>(array: &'a mut [toml::Value], key: &str) -> Result<&'a mut toml::Value, String> {
    let len = array.len();
    let i: usize = key
        .parse()
        .map_err(|_| format!("`{key}` is not an index into an array"))?;
    array.get_mut(i).ok_or(format!(
        "index {i} is out of range (the array has {len} entries)"
    ))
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
        let mut t: toml::Table = "a = 1\nlist = [1]".parse().unwrap();
        assert!(apply(&mut t, "a.b=1").unwrap_err().contains("not a table"));
        assert!(
            apply(&mut t, "list.5=1")
                .unwrap_err()
                .contains("out of range")
        );
        assert!(
            apply(&mut t, "novalue")
                .unwrap_err()
                .contains("dotted.key=value")
        );
        assert!(
            apply(&mut t, "a..b=1")
                .unwrap_err()
                .contains("not a dotted key path")
        );
    }
}
