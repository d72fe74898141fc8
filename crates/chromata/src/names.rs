//! Name matching for tables, observers and methods: case- and punctuation-insensitive, as in
//! colour-science, so "CIE 1931 2", "cie-1931-2" and "CIE1931_2" all name the same observer —
//! except a decimal point between digits, which is part of the name: "FL3.1" is not "FL31"
//! (which is refused, suggesting "FL3.1").

use crate::error::{Error, Result};

/// The canonical form of a name: lower-case letters and digits, and any "." between two digits.
pub fn canonical(name: &str) -> String {
    canonical_chars(name).collect()
}

/// The characters of `canonical(name)`, without building it (a "." between two digits is kept:
/// its neighbours are ASCII digits exactly when the bytes beside it are, as a character of more
/// than one byte has none below 0x80).
fn canonical_chars(name: &str) -> impl Iterator<Item = char> + '_ {
    let bytes = name.as_bytes();
    name.char_indices().flat_map(move |(i, c)| {
        let dot =
            c == '.' && i > 0 && bytes[i - 1].is_ascii_digit() && bytes.get(i + 1).is_some_and(u8::is_ascii_digit);
        c.is_alphanumeric().then(|| c.to_lowercase()).into_iter().flatten().chain(dot.then_some('.'))
    })
}

/// Finds `name` among `(canonical_alias, value)` entries, or an `UnknownName` error listing
/// `display` (the names a user should see) and the closest of them. The aliases are compared
/// in canonical form character by character, not built one string each (a curve's lookup among
/// its forty aliases was a microsecond a call).
pub fn lookup<T: Copy>(kind: &'static str, name: &str, entries: &[(&str, T)], display: &[&str]) -> Result<T> {
    let key = canonical(name);
    entries
        .iter()
        .find(|(alias, _)| canonical_chars(alias).eq(key.chars()))
        .map(|(_, v)| *v)
        .ok_or_else(|| unknown(kind, name, display))
}

/// The `UnknownName` error for `name`, suggesting the closest of `known`.
pub fn unknown(kind: &'static str, name: &str, known: &[&str]) -> Error {
    Error::UnknownName {
        kind,
        name: name.to_string(),
        known: known.iter().map(|s| s.to_string()).collect(),
        suggestions: suggest(name, known),
    }
}

/// The known names within a small edit distance of `name` (Damerau–Levenshtein on the canonical
/// forms, so a swapped pair of letters counts once: "Bradfrod" → "Bradford", "sRBG" → "sRGB",
/// "D56" → "D50", "D55" or "D65"), closest first, at most three.
pub fn suggest(name: &str, known: &[&str]) -> Vec<String> {
    let key = canonical(name);
    if key.is_empty() {
        return Vec::new();
    }
    let limit = (key.chars().count() / 3).clamp(1, 3);
    // A name that differs only by a decimal point ("FL31" for "FL3.1") comes first.
    let undotted = |s: &str| s.replace('.', "");
    let mut scored: Vec<(usize, bool, &str)> = known
        .iter()
        .map(|k| {
            let c = canonical(k);
            (strsim::damerau_levenshtein(&key, &c), undotted(&c) != undotted(&key), *k)
        })
        .filter(|(d, _, _)| *d <= limit)
        .collect();
    scored.sort_by_key(|(d, dotted_apart, _)| (*d, *dotted_apart));
    let best = scored.first().map(|(d, _, _)| *d);
    let close: Vec<String> =
        scored.into_iter().filter(|(d, _, _)| Some(*d) == best).take(3).map(|(_, _, k)| k.to_string()).collect();
    if !close.is_empty() || key.chars().count() < 2 {
        return close;
    }
    // A part of a name, its start or its end ("ohno" → "Ohno 2013", "10" → the 10° observers):
    // too far by edit distance, but what a user types who remembers half the name.
    known
        .iter()
        .filter(|k| {
            let c = canonical(k);
            c.starts_with(&key) || c.ends_with(&key)
        })
        .take(3)
        .map(|k| k.to_string())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_ignores_case_and_punctuation() {
        assert_eq!(canonical("CIE 1931 2"), "cie19312");
        assert_eq!(canonical("cie-1931_2°"), "cie19312");
        assert_eq!(canonical("LED-B1"), canonical("led b1"));
        // A decimal point between digits is kept: FL3.1 and FL31 are different names.
        assert_eq!(canonical("FL3.1"), "fl3.1");
        assert_ne!(canonical("FL3.1"), canonical("FL31"));
        assert_eq!(canonical("Rec.2020"), "rec2020");
        // Dots at the ends or beside other characters, and letters of more than one byte (or
        // whose lower case is more than one character) beside them.
        for (name, want) in [
            (".5", "5"),
            ("5.", "5"),
            ("1.2.3", "1.2.3"),
            ("1..2", "12"),
            ("é.5", "é5"),
            ("5.é", "5é"),
            ("İ2.5", "i\u{307}2.5"),
            ("Ⅻ.1", "ⅻ1"),
        ] {
            assert_eq!(canonical(name), want, "{name}");
        }
        // The lookup compares in canonical form as `canonical` gives it.
        assert_eq!(lookup("t", "fl 3.1", &[("FL31", 0), ("FL3.1", 1)], &[]).unwrap(), 1);
        assert_eq!(lookup("t", "İ", &[("i", 0), ("İ", 1)], &[]).unwrap(), 1);
    }

    #[test]
    fn a_decimal_name_is_matched_exactly_or_refused_with_a_suggestion() {
        let entries = [("FL1", 0), ("FL3", 3), ("FL11", 11), ("FL3.1", 1), ("FL3.10", 2)];
        let display = ["FL1", "FL3", "FL11", "FL3.1", "FL3.10"];
        assert_eq!(lookup("illuminant", "fl 3.1", &entries, &display).unwrap(), 1);
        let msg = lookup("illuminant", "FL31", &entries, &display).unwrap_err().to_string();
        assert!(msg.contains("did you mean \"FL3.1\""), "{msg}"); // first, before FL1, FL3, FL11
    }

    #[test]
    fn lookup_reports_known_names() {
        let entries = [("Linear", 1), ("Sprague", 2)];
        assert_eq!(lookup("method", "SPRAGUE", &entries, &["Linear", "Sprague"]), Ok(2));
        let err = lookup("method", "spline", &entries, &["Linear", "Sprague"]).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("spline") && msg.contains("Linear, Sprague"), "{msg}");
    }

    #[test]
    fn typos_get_suggestions() {
        assert_eq!(suggest("Bradfrod", &["Bradford", "CAT02", "CAT16"]), vec!["Bradford"]);
        assert_eq!(suggest("sRBG", &["sRGB", "Rec.2020", "Display P3"]), vec!["sRGB"]);
        // D56 is one edit from D50, D55 and D65 (a swap counts once): all three are offered.
        assert_eq!(suggest("D56", &["D50", "D55", "D65", "A"]), vec!["D50", "D55", "D65"]);
        assert!(suggest("completely different", &["sRGB"]).is_empty());
        // The start or the end of a longer name, when no name is within the edit distance.
        assert_eq!(suggest("ohno", &["exact", "Ohno 2013", "Robertson 1968"]), vec!["Ohno 2013"]);
        let observers = ["CIE 1931 2", "CIE 1964 10", "CIE 2015 2", "CIE 2015 10"];
        assert_eq!(suggest("10", &observers), vec!["CIE 1964 10", "CIE 2015 10"]);
        assert!(suggest("2", &observers).is_empty()); // one character names nothing
        assert!(suggest("obs", &observers).is_empty());
        let msg = lookup("method", "Sprauge", &[("Sprague", 1)], &["Sprague"]).unwrap_err().to_string();
        assert!(msg.contains("did you mean \"Sprague\"?"), "{msg}");
    }
}
