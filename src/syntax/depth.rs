//! A cheap pre-scan that bounds the nesting depth of a file before pest (a recursive parser) sees it.

/// Returns the byte offset and a description of the first place where brackets, vectors, `?:`,
/// directives or chains of prefix operators nest more than `limit` levels deep.
pub(super) fn check(text: &str, limit: usize) -> Option<(usize, &'static str)> {
    let b = text.as_bytes();
    // Open brackets, each with the `<`/`?` count of the frame it interrupted.
    let mut frames: Vec<usize> = Vec::new();
    let mut angles = 0usize;
    let mut total_angles = 0usize;
    let mut directives = 0usize;
    let mut prefix_run = 0usize;
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        // Runs of letters, digits, `.`, `,` and `_` change no count and end a run of prefix
        // operators: skipped in a tight loop, because a mesh file is almost all of them (a 1M-
        // triangle mesh2 spent 15% of its whole process here at one byte per round of the match).
        if PLAIN[c as usize] {
            prefix_run = 0;
            i += 1;
            while i < b.len() && PLAIN[b[i] as usize] {
                i += 1;
            }
            continue;
        }
        match c {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut level = 0usize;
                while i < b.len() {
                    if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
                        level += 1;
                        if level > limit {
                            return Some((i, "block comments"));
                        }
                        i += 2;
                    } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
                        level -= 1;
                        i += 2;
                        if level == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
                prefix_run = 0;
                continue;
            }
            b' ' | b'\t' | b'\r' | b'\n' => {
                i += 1;
                while i < b.len() && matches!(b[i], b' ' | b'\t' | b'\r' | b'\n') {
                    i += 1;
                }
                continue;
            }
            _ => {}
        }
        if matches!(c, b'-' | b'+' | b'!') {
            prefix_run += 1;
            if prefix_run > limit {
                return Some((i, "prefix operators"));
            }
        } else {
            prefix_run = 0;
        }
        match c {
            b'(' | b'[' | b'{' => {
                frames.push(angles);
                angles = 0;
            }
            b')' | b']' | b'}' => {
                total_angles -= angles;
                angles = frames.pop().unwrap_or(0);
            }
            b'<' | b'?' if b.get(i + 1) != Some(&b'=') => {
                angles += 1;
                total_angles += 1;
            }
            b'>' if b.get(i + 1) != Some(&b'=') && angles > 0 => {
                angles -= 1;
                total_angles -= 1;
            }
            b'#' => {
                let mut j = i + 1;
                while j < b.len() && (b[j] == b' ' || b[j] == b'\t') {
                    j += 1;
                }
                let start = j;
                while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                    j += 1;
                }
                match &text[start..j] {
                    "if" | "ifdef" | "ifndef" | "while" | "for" | "switch" | "macro" => {
                        directives += 1
                    }
                    "end" => directives = directives.saturating_sub(1),
                    _ => {}
                }
                i = j;
                if frames.len() + total_angles + directives > limit {
                    return Some((i, "brackets, vectors and directives"));
                }
                continue;
            }
            _ => {}
        }
        if frames.len() + total_angles + directives > limit {
            return Some((i, "brackets, vectors and directives"));
        }
        i += 1;
    }
    None
}

/// Bytes that never open or close anything the scan counts and are not prefix operators.
const PLAIN: [bool; 256] = {
    let mut t = [false; 256];
    let mut c = 0;
    while c < 256 {
        let b = c as u8;
        t[c] = b.is_ascii_alphanumeric() || b == b'.' || b == b',' || b == b'_';
        c += 1;
    }
    t
};

#[cfg(test)]
mod tests {
    use super::check;

    #[test]
    fn ordinary_text_passes() {
        assert_eq!(
            check("sphere { <0,1,2>, 1 } #if (a < b) #end // ((((", 8),
            None
        );
    }

    #[test]
    fn plain_runs_keep_positions_and_prefix_runs() {
        // A plain run between prefix operators ends the run: `-a-a-...` never nests.
        assert_eq!(check(&"-a".repeat(40), 10), None);
        // Positions are unchanged by the skipped runs: the 11th bracket is reported.
        let text = "abc1.5, (".repeat(11);
        assert_eq!(check(&text, 10).map(|r| r.0), Some(text.len() - 1));
        // Whitespace does not end a prefix run, as before.
        assert!(check(&"- ".repeat(20), 10).is_some());
    }

    #[test]
    fn deep_brackets_are_found() {
        let text = "(".repeat(20);
        assert_eq!(check(&text, 10).map(|r| r.0), Some(10));
        assert!(check(&"-".repeat(20), 10).is_some());
        assert!(check(&"#if (1) ".repeat(20), 10).is_some());
    }
}
