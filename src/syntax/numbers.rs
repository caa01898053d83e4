//! Fast scanning of raw number lists (mesh2 vectors and indices).
//!
//! The grammar keeps the body of `vertex_vectors { ... }` and its kin as one span of text
//! ([`crate::syntax::ast::Body::Numbers`]) when it holds only numbers, vectors, signs, commas,
//! whitespace and comments. [`scan_number_list`] reads that text without building any tree.

/// One entry of a number list: a float (`3`, `-0.5`, the count at the head of a list, a texture index
/// of `face_indices`) or a vector `<a, b, c>` of 2 to 5 components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NumberListEntry {
    Float(f64),
    Vector { comps: [f64; 5], len: u8 },
}

impl NumberListEntry {
    /// The components of a vector (one element for a float).
    pub fn components(&self) -> &[f64] {
        match self {
            NumberListEntry::Float(v) => std::slice::from_ref(v),
            NumberListEntry::Vector { comps, len } => &comps[..*len as usize],
        }
    }
}

/// Scans a number list. Entries may be separated by commas (optional, as in POV-Ray); vector
/// components must be. Returns the entries with the byte offset (in `text`) where each starts, or the
/// offset and message of the first error.
pub fn scan_number_list(text: &str) -> Result<Vec<(NumberListEntry, usize)>, (usize, String)> {
    let mut s = Scanner {
        b: text.as_bytes(),
        i: 0,
    };
    let mut out = Vec::with_capacity(text.len() / 24);
    loop {
        s.skip()?;
        if s.i >= s.b.len() {
            break;
        }
        let start = s.i;
        if s.b[s.i] == b'<' {
            s.i += 1;
            let mut comps = [0.0; 5];
            let mut len = 0usize;
            loop {
                let v = s.signed_number()?;
                if len == 5 {
                    return Err((start, "a vector has at most 5 components".into()));
                }
                comps[len] = v;
                len += 1;
                s.skip()?;
                match s.b.get(s.i) {
                    Some(b',') => s.i += 1,
                    Some(b'>') => {
                        s.i += 1;
                        break;
                    }
                    _ => return Err((s.i, "expected `,` or `>` in a vector".into())),
                }
            }
            if len < 2 {
                return Err((start, "a vector needs at least 2 components".into()));
            }
            out.push((
                NumberListEntry::Vector {
                    comps,
                    len: len as u8,
                },
                start,
            ));
        } else {
            let v = s.signed_number()?;
            out.push((NumberListEntry::Float(v), start));
        }
        s.skip()?;
        if s.b.get(s.i) == Some(&b',') {
            s.i += 1;
        }
    }
    Ok(out)
}

struct Scanner<'a> {
    b: &'a [u8],
    i: usize,
}

impl Scanner<'_> {
    /// Skips whitespace and (nested block or line) comments.
    fn skip(&mut self) -> Result<(), (usize, String)> {
        while self.i < self.b.len() {
            match self.b[self.i] {
                b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c | 0x1a => self.i += 1,
                b'/' if self.b.get(self.i + 1) == Some(&b'/') => {
                    while self.i < self.b.len() && self.b[self.i] != b'\n' {
                        self.i += 1;
                    }
                }
                b'/' if self.b.get(self.i + 1) == Some(&b'*') => {
                    let start = self.i;
                    let mut level = 0usize;
                    loop {
                        if self.i >= self.b.len() {
                            return Err((start, "unterminated comment".into()));
                        }
                        if self.b[self.i] == b'/' && self.b.get(self.i + 1) == Some(&b'*') {
                            level += 1;
                            self.i += 2;
                        } else if self.b[self.i] == b'*' && self.b.get(self.i + 1) == Some(&b'/') {
                            level -= 1;
                            self.i += 2;
                            if level == 0 {
                                break;
                            }
                        } else {
                            self.i += 1;
                        }
                    }
                }
                _ => break,
            }
        }
        Ok(())
    }

    /// `[+|-]* number`, with whitespace allowed after a sign.
    fn signed_number(&mut self) -> Result<f64, (usize, String)> {
        let mut negative = false;
        loop {
            self.skip()?;
            match self.b.get(self.i) {
                Some(b'-') => negative = !negative,
                Some(b'+') => {}
                _ => break,
            }
            self.i += 1;
        }
        let start = self.i;
        let b = self.b;
        let mut j = start;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        let int_end = j;
        if j < b.len() && b[j] == b'.' {
            j += 1;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
        }
        if j == start || (j == start + 1 && int_end == start) {
            return Err((start, "expected a number".into()));
        }
        if j < b.len() && (b[j] == b'e' || b[j] == b'E') {
            let mut k = j + 1;
            if k < b.len() && (b[k] == b'+' || b[k] == b'-') {
                k += 1;
            }
            let digits = k;
            while k < b.len() && b[k].is_ascii_digit() {
                k += 1;
            }
            if k > digits {
                j = k;
            }
        }
        self.i = j;
        // Integers (face indices, counts) are the common case: read them without the float parser.
        let v = if int_end == j && j - start < 16 {
            b[start..j]
                .iter()
                .fold(0u64, |acc, d| acc * 10 + u64::from(d - b'0')) as f64
        } else {
            let s = std::str::from_utf8(&b[start..j])
                .map_err(|_| (start, "expected a number".to_string()))?;
            super::parser::parse_number(s)
        };
        Ok(if negative { -v } else { v })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_and_vectors() {
        let r =
            scan_number_list(" 3, <1,2,3>, <-1.5, .5, 1e2> /* c /* n */ */ <0, - 1,+2>\n// x\n")
                .unwrap();
        let vals: Vec<Vec<f64>> = r.iter().map(|(e, _)| e.components().to_vec()).collect();
        assert_eq!(
            vals,
            vec![
                vec![3.0],
                vec![1.0, 2.0, 3.0],
                vec![-1.5, 0.5, 100.0],
                vec![0.0, -1.0, 2.0]
            ]
        );
        assert_eq!(r[1].1, 4);
    }

    #[test]
    fn face_indices_with_texture_indices() {
        let r = scan_number_list("2, <0,1,2>, 0, 1, 2 <1,2,3> 4").unwrap();
        assert_eq!(r.len(), 7);
        assert_eq!(r[4].0, NumberListEntry::Float(2.0));
    }

    #[test]
    fn errors_have_offsets() {
        assert_eq!(scan_number_list("<1,2").unwrap_err().0, 4);
        assert_eq!(scan_number_list("1, <1>").unwrap_err().0, 3);
        assert!(scan_number_list("1.e-3, 2.").is_ok());
    }
}
