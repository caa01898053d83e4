//! Fast scanning of raw number lists (mesh2 vectors and indices).
//!
//! The grammar keeps the body of `vertex_vectors { ... }` and its kin as one span of text
//! ([`crate::syntax::ast::Body::Numbers`]) when it holds only numbers, vectors, signs, commas,
//! whitespace and comments ([`is_plain_number_list`] decides). [`NumberScanner`] reads that text
//! one entry at a time, so a caller can put the numbers straight into its own compact arrays: a
//! 60 MB mesh2 never becomes a list of tokens or values.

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

/// Whether `text` (a block body) is a plain number list: digits, `.`, exponents, signs, `,`, `<`,
/// `>`, whitespace and comments only. Anything else (an identifier, an operator other than a sign,
/// a directive, a string) means the body must be parsed as generic items. One pass over the bytes;
/// it does not check the arrangement (a misplaced `,` is the scanner's error, with its offset).
pub fn is_plain_number_list(text: &str) -> bool {
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'0'..=b'9' | b'.' | b',' | b'<' | b'>' | b'+' | b'-' => i += 1,
            b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c | 0x1a => i += 1,
            // An exponent marker only right after a mantissa: a lone `e` is an identifier.
            b'e' | b'E' if i > 0 && (b[i - 1].is_ascii_digit() || b[i - 1] == b'.') => i += 1,
            b'/' => match b.get(i + 1) {
                Some(b'/') => {
                    while i < b.len() && b[i] != b'\n' {
                        i += 1;
                    }
                }
                Some(b'*') => match skip_block_comment(b, i) {
                    Some(end) => i = end,
                    None => return false,
                },
                _ => return false,
            },
            _ => return false,
        }
    }
    true
}

/// The end of the (nested) block comment starting at `start`, or `None` if it is unterminated.
fn skip_block_comment(b: &[u8], start: usize) -> Option<usize> {
    let mut i = start;
    let mut level = 0usize;
    loop {
        if i >= b.len() {
            return None;
        }
        if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
            level += 1;
            i += 2;
        } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
            level -= 1;
            i += 2;
            if level == 0 {
                return Some(i);
            }
        } else {
            i += 1;
        }
    }
}

/// A scanning error: the byte offset in the text and a message.
pub type ScanError = (usize, String);

/// Reads a number list one entry at a time: entries may be separated by commas (optional, as in
/// POV-Ray); vector components must be. A sign after a number continues it (`1 -2` is `-1`, as
/// POV-Ray reads it). Yields each entry with the byte offset (in the text) where it starts; after
/// the first error it yields nothing more.
pub struct NumberScanner<'a> {
    s: Scanner<'a>,
    failed: bool,
}

impl<'a> NumberScanner<'a> {
    /// A scanner over `text`.
    pub fn new(text: &'a str) -> NumberScanner<'a> {
        NumberScanner {
            s: Scanner {
                b: text.as_bytes(),
                i: 0,
            },
            failed: false,
        }
    }

    /// A bound on the number of entries left (every entry takes at least one byte and a separator
    /// or bracket): for reserving capacity without trusting a count written in the file.
    pub fn max_remaining(&self) -> usize {
        (self.s.b.len() - self.s.i).div_ceil(2)
    }

    fn entry(&mut self) -> Result<Option<(NumberListEntry, usize)>, ScanError> {
        let s = &mut self.s;
        s.skip()?;
        if s.i >= s.b.len() {
            return Ok(None);
        }
        let start = s.i;
        let entry = if s.b[s.i] == b'<' {
            s.i += 1;
            let mut comps = [0.0; 5];
            let mut len = 0usize;
            loop {
                let v = s.sum()?;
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
            s.skip()?;
            if matches!(s.b.get(s.i), Some(b'+' | b'-')) {
                return Err((
                    s.i,
                    "arithmetic on vectors is not supported in a number list".into(),
                ));
            }
            NumberListEntry::Vector {
                comps,
                len: len as u8,
            }
        } else {
            NumberListEntry::Float(s.sum()?)
        };
        s.skip()?;
        if s.b.get(s.i) == Some(&b',') {
            s.i += 1;
        }
        Ok(Some((entry, start)))
    }
}

impl Iterator for NumberScanner<'_> {
    type Item = Result<(NumberListEntry, usize), ScanError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        match self.entry() {
            Ok(e) => e.map(Ok),
            Err(e) => {
                self.failed = true;
                Some(Err(e))
            }
        }
    }
}

/// Scans a whole number list into entries with their offsets (see [`NumberScanner`]), or the
/// offset and message of the first error. Meant for short lists; long ones should be streamed.
pub fn scan_number_list(text: &str) -> Result<Vec<(NumberListEntry, usize)>, ScanError> {
    NumberScanner::new(text).collect()
}

struct Scanner<'a> {
    b: &'a [u8],
    i: usize,
}

impl Scanner<'_> {
    /// Skips whitespace and (nested block or line) comments.
    #[inline]
    fn skip(&mut self) -> Result<(), ScanError> {
        while self.i < self.b.len() {
            match self.b[self.i] {
                b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c | 0x1a => self.i += 1,
                b'/' if self.b.get(self.i + 1) == Some(&b'/') => {
                    while self.i < self.b.len() && self.b[self.i] != b'\n' {
                        self.i += 1;
                    }
                }
                b'/' if self.b.get(self.i + 1) == Some(&b'*') => {
                    self.i = skip_block_comment(self.b, self.i)
                        .ok_or_else(|| (self.i, "unterminated comment".to_string()))?;
                }
                _ => break,
            }
        }
        Ok(())
    }

    /// `n (+|- n)*`: POV-Ray reads `1 -2` as one subtraction, so a sign after a number continues it.
    #[inline]
    fn sum(&mut self) -> Result<f64, ScanError> {
        let mut v = self.signed_number()?;
        loop {
            self.skip()?;
            match self.b.get(self.i) {
                Some(b'+') => {
                    self.i += 1;
                    v += self.signed_number()?;
                }
                Some(b'-') => {
                    self.i += 1;
                    v -= self.signed_number()?;
                }
                _ => return Ok(v),
            }
        }
    }

    /// `[+|-]* number`, with whitespace allowed after a sign.
    #[inline]
    fn signed_number(&mut self) -> Result<f64, ScanError> {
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
        // The digits as an integer, for the exact fast path below.
        let mut mantissa = 0u64;
        let mut digits = 0usize;
        while j < b.len() && b[j].is_ascii_digit() {
            mantissa = mantissa
                .wrapping_mul(10)
                .wrapping_add(u64::from(b[j] - b'0'));
            digits += 1;
            j += 1;
        }
        let int_end = j;
        let mut frac = 0usize;
        if j < b.len() && b[j] == b'.' {
            j += 1;
            while j < b.len() && b[j].is_ascii_digit() {
                mantissa = mantissa
                    .wrapping_mul(10)
                    .wrapping_add(u64::from(b[j] - b'0'));
                digits += 1;
                frac += 1;
                j += 1;
            }
        }
        if j == start || (j == start + 1 && int_end == start) {
            return Err((start, "expected a number".into()));
        }
        let mut has_exp = false;
        if j < b.len() && (b[j] == b'e' || b[j] == b'E') {
            let mut k = j + 1;
            if k < b.len() && (b[k] == b'+' || b[k] == b'-') {
                k += 1;
            }
            let exp_digits = k;
            while k < b.len() && b[k].is_ascii_digit() {
                k += 1;
            }
            if k > exp_digits {
                j = k;
                has_exp = true;
            }
        }
        self.i = j;
        // Clinger's fast path: up to 15 digits is an integer below 2^53, and 10^k for k <= 22 is
        // exact, so one division rounds once and gives the correctly rounded value (what the
        // general parser returns). Mesh files are almost all of this kind.
        let v = if !has_exp && digits <= 15 && frac <= 22 {
            mantissa as f64 / POW10[frac]
        } else {
            let s = std::str::from_utf8(&b[start..j])
                .map_err(|_| (start, "expected a number".to_string()))?;
            super::parser::parse_number(s)
        };
        Ok(if negative { -v } else { v })
    }
}

/// 10^0 to 10^22, all exactly representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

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
    fn signs_after_numbers_continue_them() {
        let r = scan_number_list("2 -1, <1 - 0.5, -2 + -1, 3>").unwrap();
        let vals: Vec<Vec<f64>> = r.iter().map(|(e, _)| e.components().to_vec()).collect();
        assert_eq!(vals, vec![vec![1.0], vec![0.5, -3.0, 3.0]]);
        assert_eq!(scan_number_list("<1,2,3> - 1").unwrap_err().0, 8);
    }

    #[test]
    fn errors_have_offsets() {
        assert_eq!(scan_number_list("<1,2").unwrap_err().0, 4);
        assert_eq!(scan_number_list("1, <1>").unwrap_err().0, 3);
        assert!(scan_number_list("1.e-3, 2.").is_ok());
    }

    #[test]
    fn fast_decimal_path_rounds_like_the_general_parser() {
        // A fixed pseudo-random sweep over the shapes mesh files use ("%.6f", integers, long
        // fractions), each compared with Rust's correctly rounded parser.
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let int = x % 100_000;
            let frac = (x >> 20) % 1_000_000_000;
            let places = 1 + (x >> 50) as usize % 9;
            let text = format!("{int}.{:0places$}", frac % 10u64.pow(places as u32));
            let got = scan_number_list(&text).unwrap()[0].0;
            assert_eq!(got, NumberListEntry::Float(text.parse().unwrap()), "{text}");
        }
        for text in [
            "0.1",
            "0.3",
            "123456789012345",
            "1234567890123456789",
            "1e22",
            "2.5e-3",
        ] {
            let got = scan_number_list(text).unwrap()[0].0;
            assert_eq!(got, NumberListEntry::Float(text.parse().unwrap()), "{text}");
        }
    }

    #[test]
    fn streaming_stops_after_the_first_error() {
        let mut s = NumberScanner::new("1, <2,3>, foo, 4");
        assert!(matches!(s.next(), Some(Ok((NumberListEntry::Float(_), 0)))));
        assert!(matches!(
            s.next(),
            Some(Ok((NumberListEntry::Vector { len: 2, .. }, 3)))
        ));
        assert_eq!(s.next().unwrap().unwrap_err().0, 10);
        assert!(s.next().is_none());
    }

    #[test]
    fn plain_number_lists() {
        assert!(is_plain_number_list(
            " 3, <1,2,3>, <-1.5e-3, .5E2, 1.e3> // c d\n /* x /* y */ } */ 4"
        ));
        assert!(is_plain_number_list(""));
        for text in [
            "<a, 1, 2>",
            "e",
            "<1,2,3>*2",
            "1/2",
            "#declare",
            "\"s\"",
            "<1,2,3> /* open",
            "1, E",
        ] {
            assert!(!is_plain_number_list(text), "{text}");
        }
    }
}
