//! "Did you mean ...?": nearest names by edit distance.

/// Levenshtein distance between two strings (by characters).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a likely typo
/// (distance at most a third of the name's length, at least 1, or one is a
/// prefix of the other and the name is at least three characters long). Ties
/// go to the earlier candidate.
pub fn closest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let len = name.chars().count();
    let limit = (len / 3).max(1);
    let mut best: Option<(usize, &'a str)> = None;
    for c in candidates {
        if c == name {
            continue;
        }
        let related = name.len() >= 3 && (c.starts_with(name) || name.starts_with(c));
        // The distance is at least the difference in length: skip the
        // computation for candidates that cannot be within the limit.
        if !related && c.chars().count().abs_diff(len) > limit {
            continue;
        }
        let d = edit_distance(name, c);
        if d <= limit || related {
            let d = if related { d.min(limit) } else { d };
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, c));
            }
        }
    }
    best.map(|(_, c)| c)
}

/// `Some("did you mean `x`?")` when a candidate is close.
pub fn did_you_mean<'a, I>(name: &str, candidates: I) -> Option<String>
where
    I: IntoIterator<Item = &'a str>,
{
    closest(name, candidates).map(|c| format!("did you mean `{c}`?"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("turn_towrd", "turn_toward"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn suggestions() {
        let names = ["turn_toward", "turn_stop", "go_toward"];
        assert_eq!(closest("turn_towrd", names), Some("turn_toward"));
        assert_eq!(closest("fly", names), None);
        // A prefix of at least three characters is related.
        assert_eq!(closest("turn", names), Some("turn_toward"));
        assert_eq!(closest("go_toward_visitor", names), Some("go_toward"));
        // A short candidate that starts the name is related too.
        assert_eq!(closest("dist", ["d", "A"]), Some("d"));
        assert_eq!(closest("dd", ["d", "A"]), Some("d"));
        // A name shorter than three characters only by distance.
        assert_eq!(closest("tu", names), None);
    }
}
