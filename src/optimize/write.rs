//! The optimised scene as a file: the original scene text with the changed
//! values put in place (toml_edit keeps every comment, the order and the
//! layout; an array element keeps its place in the line), a comment at the
//! top saying how it was made. Values are written as Rust's shortest
//! round-trip decimal, so the file reads back to exactly the numbers the
//! optimiser evaluated.

use toml_edit::{DocumentMut, Item, Value};

/// `text` with every `key=value` of `assignments` set (dotted keys, array
/// elements by index, as `--set` takes them), and `header` (lines) as a
/// comment above the first line.
pub fn rewrite(text: &str, assignments: &[String], header: &[String]) -> Result<String, String> {
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| format!("not valid TOML: {}", e.message()))?;
    for a in assignments {
        let (path, value) = a
            .split_once('=')
            .ok_or_else(|| format!("`{a}`: expected dotted.key=value"))?;
        let keys: Vec<&str> = path.trim().split('.').collect();
        let value = parse_value(value.trim());
        set(doc.as_item_mut(), &keys, value).map_err(|e| format!("{}: {e}", path.trim()))?;
    }
    let mut out = String::new();
    for line in header {
        out.push_str("# ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&doc.to_string());
    Ok(out)
}

/// The value as `--set` reads it: TOML, else a bare string.
fn parse_value(text: &str) -> Value {
    text.parse::<Value>()
        .unwrap_or_else(|_| Value::from(text.to_string()))
}

fn set(item: &mut Item, keys: &[&str], value: Value) -> Result<(), String> {
    let (first, rest) = keys.split_first().ok_or("an empty key path")?;
    if let Some(array) = item.as_array_mut() {
        let len = array.len();
        let i: usize = first
            .parse()
            .map_err(|_| format!("`{first}` is not an index into an array"))?;
        let slot = array
            .get_mut(i)
            .ok_or_else(|| format!("index {i} is out of range (the array has {len} entries)"))?;
        return set_value(slot, rest, value);
    }
    if let Some(array) = item.as_array_of_tables_mut() {
        let len = array.len();
        let i: usize = first
            .parse()
            .map_err(|_| format!("`{first}` is not an index into an array"))?;
        let table = array
            .get_mut(i)
            .ok_or_else(|| format!("index {i} is out of range (the array has {len} entries)"))?;
        let (key, rest) = rest
            .split_first()
            .ok_or("cannot replace a whole table here")?;
        let entry = table.entry(key).or_insert(Item::None);
        return place(entry, rest, value);
    }
    let table = item
        .as_table_like_mut()
        .ok_or_else(|| format!("`{first}` is below a value that holds no keys"))?;
    if rest.is_empty() {
        match table.get_mut(first) {
            Some(Item::Value(old)) => replace(old, value),
            _ => {
                table.insert(first, Item::Value(value));
            }
        }
        return Ok(());
    }
    if table.get(first).is_none() {
        let mut t = toml_edit::Table::new();
        t.set_implicit(true);
        table.insert(first, Item::Table(t));
    }
    let entry = table.get_mut(first).expect("just inserted");
    set(entry, rest, value)
}

/// Puts `value` at `rest` below `entry` (an empty `rest`: in `entry`).
fn place(entry: &mut Item, rest: &[&str], value: Value) -> Result<(), String> {
    if rest.is_empty() {
        match entry {
            Item::Value(old) => replace(old, value),
            other => *other = Item::Value(value),
        }
        return Ok(());
    }
    if entry.is_none() {
        *entry = Item::Table(toml_edit::Table::new());
    }
    set(entry, rest, value)
}

fn set_value(slot: &mut Value, rest: &[&str], value: Value) -> Result<(), String> {
    if rest.is_empty() {
        replace(slot, value);
        return Ok(());
    }
    let (first, more) = rest.split_first().expect("not empty");
    match slot {
        Value::Array(a) => {
            let len = a.len();
            let i: usize = first
                .parse()
                .map_err(|_| format!("`{first}` is not an index into an array"))?;
            let s = a.get_mut(i).ok_or_else(|| {
                format!("index {i} is out of range (the array has {len} entries)")
            })?;
            set_value(s, more, value)
        }
        Value::InlineTable(t) => {
            if more.is_empty() {
                match t.get_mut(first) {
                    Some(old) => replace(old, value),
                    None => {
                        t.insert(*first, value);
                    }
                }
                Ok(())
            } else {
                let s = t
                    .get_mut(first)
                    .ok_or_else(|| format!("`{first}` is not in the inline table"))?;
                set_value(s, more, value)
            }
        }
        _ => Err(format!("`{first}` is below a value that holds no keys")),
    }
}

/// `old` becomes `new`, keeping the spaces and comment around it.
fn replace(old: &mut Value, mut new: Value) {
    *new.decor_mut() = old.decor().clone();
    *old = new;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_change_in_place_and_comments_stay() {
        let text = "# a scene\n[hardpoints]   # the corner\nuca_front_m = [0.1, 0.46, 0.485]  # A's front pivot\nname = \"x\"\n\n[quarter_car]\nmass_kg = 400.0 # sprung\n";
        let out = rewrite(
            text,
            &[
                "hardpoints.uca_front_m.2=0.49123457".into(),
                "quarter_car.mass_kg=412.5".into(),
                "quarter_car.new_key=1.0".into(),
                "road.class=C".into(),
            ],
            &["made by a test".into()],
        )
        .unwrap();
        assert!(out.starts_with("# made by a test\n# a scene\n"), "{out}");
        assert!(
            out.contains("uca_front_m = [0.1, 0.46, 0.49123457]  # A's front pivot"),
            "{out}"
        );
        assert!(out.contains("mass_kg = 412.5 # sprung"), "{out}");
        let back: toml::Table = out.parse().unwrap();
        assert_eq!(
            back["hardpoints"]["uca_front_m"][2].as_float(),
            Some(0.49123457)
        );
        assert_eq!(back["quarter_car"]["new_key"].as_float(), Some(1.0));
        assert_eq!(back["road"]["class"].as_str(), Some("C"));
        let e = rewrite(text, &["hardpoints.uca_front_m.7=1".into()], &[]).unwrap_err();
        assert!(e.contains("out of range"), "{e}");
    }
}
