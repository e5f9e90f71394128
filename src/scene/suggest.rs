//! "Did you mean …?" for a misspelt key: the valid name nearest to what was
//! written, by the optimal-string-alignment edit distance (Levenshtein with
//! adjacent transpositions; Damerau 1964, as rustc and cargo suggest names),
//! and the serde messages for unknown keys and variants extended with it.

/// The edit distance between `a` and `b`: insertions, deletions,
/// substitutions and transpositions of adjacent characters, each 1.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let (n, m) = (a.len(), b.len());
    let mut d = vec![vec![0usize; m + 1]; n + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[n][m]
}

/// The candidate nearest `word`, if it is near enough to be a slip: within
/// a third of the word's length, rounded up (at least 1, at most 4 edits), or one that
/// differs only in case or in a missing unit suffix (`wheel_center` for
/// `wheel_center_m`).
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = word.to_lowercase();
    let limit = word.chars().count().div_ceil(3).clamp(1, 4);
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = if c.to_lowercase() == lower {
            0
        } else if c.starts_with(&lower)
            && c[lower.len()..].starts_with('_')
            && c.len() - lower.len() <= 8
        {
            // a unit suffix left out: `mass` for `mass_kg`
            1
        } else {
            edit_distance(&lower, c)
        };
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

/// serde's `unknown field `x`, expected one of `a`, `b`` (or `unknown
/// variant`) with ` — did you mean `a`?` added when one is near; other
/// messages unchanged.
pub fn with_suggestion(message: &str) -> String {
    let Some(rest) = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("unknown variant `"))
    else {
        return message.to_string();
    };
    let Some((word, expected)) = rest.split_once('`') else {
        return message.to_string();
    };
    let names: Vec<&str> = expected
        .split('`')
        .skip(1)
        .step_by(2)
        .filter(|n| !n.is_empty())
        .collect();
    match nearest(word, names) {
        Some(n) => format!("{message}; did you mean `{n}`?"),
        None => message.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("wheel_centre_m", "wheel_center_m"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("same", "same"), 0);
    }

    #[test]
    fn nearest_names() {
        let keys = ["wheel_center_m", "spindle_inner_m", "tire_radius_m"];
        assert_eq!(nearest("wheel_centre_m", keys), Some("wheel_center_m"));
        assert_eq!(nearest("wheel_center", keys), Some("wheel_center_m"));
        assert_eq!(nearest("Tire_Radius_m", keys), Some("tire_radius_m"));
        assert_eq!(nearest("mass_kg", keys), None);
    }

    #[test]
    fn serde_messages_get_a_suggestion() {
        let m = "unknown field `wheel_centre_m`, expected one of `lca_front_m`, `wheel_center_m`";
        assert_eq!(
            with_suggestion(m),
            format!("{m}; did you mean `wheel_center_m`?")
        );
        let m = "unknown field `zzz`, expected one of `lca_front_m`, `wheel_center_m`";
        assert_eq!(with_suggestion(m), m);
        let m = "unknown variant `sinus`, expected one of `sine`, `bump`, `step`, `iso8608`";
        assert!(with_suggestion(m).ends_with("did you mean `sine`?"));
        assert_eq!(with_suggestion("invalid type"), "invalid type");
    }
}
