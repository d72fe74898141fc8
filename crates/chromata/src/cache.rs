//! Process-wide caches of values built from a caller's parameters (a locus table per observer
//! and grid, an Ohno table per set of options, a Mallett basis per forward model): bounded, so
//! that a process asking for ever new parameters does not grow without end.

use std::collections::HashMap;
use std::hash::Hash;

/// `map.insert(key, value)`, the map emptied first when it already holds `cap` entries. Values
/// are `Arc`s or clones handed out, so callers keep what they were given; a cleared entry is
/// built again when next asked for.
pub(crate) fn insert_bounded<K: Eq + Hash, V>(map: &mut HashMap<K, V>, cap: usize, key: K, value: V) {
    if map.len() >= cap && !map.contains_key(&key) {
        map.clear();
    }
    map.insert(key, value);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn never_holds_more_than_its_cap() {
        let mut map = HashMap::new();
        for k in 0..1000 {
            insert_bounded(&mut map, 16, k, k * 2);
            assert!(map.len() <= 16);
            assert_eq!(map.get(&k), Some(&(2 * k)));
        }
        // Replacing an entry of a full map keeps the others.
        let mut full: HashMap<i32, i32> = (0..16).map(|k| (k, k)).collect();
        insert_bounded(&mut full, 16, 3, 30);
        assert_eq!((full.len(), full[&3], full[&4]), (16, 30, 4));
    }
}
