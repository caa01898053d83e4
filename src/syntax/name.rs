//! Identifier names, interned: every spelling gets a small number once, when the parser (or the
//! interpreter) first meets it, so that symbol tables hash and compare that number instead of the text.
//!
//! A symbol lookup hashed and compared the identifier's text every time (about 130 instructions, 40,000
//! times for the `R` of `rand(R)` on the 10,000-sphere bench scene alone). The numbers are
//! process-wide (one table behind a lock, touched only when a name is made, never when it is looked
//! up), so names parsed from different files, or made at run time, agree.

use std::fmt;
use std::hash::{Hash, Hasher};
use std::ops::Deref;
use std::sync::{Arc, Mutex, OnceLock};

use crate::hash::FxHashMap;

/// An identifier or macro name as written (case-sensitive), with its interned number.
///
/// Equality and hashing use the number; ordering uses the text (for sorted name lists); it reads as a
/// `&str` through `Deref`.
#[derive(Clone)]
pub struct Name {
    id: u32,
    text: Arc<str>,
}

/// Spellings numbered when the table is made, so that the interpreter can recognise them by number;
/// the constants on [`Name`] are their positions here.
const PRESET: &[&str] = &["rand"];

/// The interner: every spelling seen so far, with its number.
fn table() -> &'static Mutex<FxHashMap<Arc<str>, u32>> {
    static TABLE: OnceLock<Mutex<FxHashMap<Arc<str>, u32>>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = FxHashMap::default();
        for (id, text) in (0u32..).zip(PRESET) {
            t.insert(Arc::from(*text), id);
        }
        Mutex::new(t)
    })
}

impl Name {
    /// The number of `rand` (the built-in function, called in scene loops).
    pub const RAND: u32 = 0;

    /// The name spelled `text` (the same number for the same spelling, process-wide).
    pub fn new(text: &str) -> Name {
        // A poisoned lock only means another thread panicked while inserting; the table is still a
        // valid map (an insert either happened or did not).
        let mut t = table().lock().unwrap_or_else(|e| e.into_inner());
        if let Some((k, &id)) = t.get_key_value(text) {
            return Name {
                id,
                text: Arc::clone(k),
            };
        }
        // 4 billion distinct spellings would take tens of gigabytes of names first; saturating only
        // keeps this free of a panic path, it is not reachable.
        let id = u32::try_from(t.len()).unwrap_or(u32::MAX);
        let text: Arc<str> = Arc::from(text);
        t.insert(Arc::clone(&text), id);
        Name { id, text }
    }

    /// The interned number.
    pub fn id(&self) -> u32 {
        self.id
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        &self.text
    }
}

impl Deref for Name {
    type Target = str;
    fn deref(&self) -> &str {
        &self.text
    }
}

impl AsRef<str> for Name {
    fn as_ref(&self) -> &str {
        &self.text
    }
}

impl PartialEq for Name {
    fn eq(&self, other: &Name) -> bool {
        self.id == other.id
    }
}

impl Eq for Name {}

impl Hash for Name {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u32(self.id);
    }
}

impl PartialOrd for Name {
    fn partial_cmp(&self, other: &Name) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Name {
    fn cmp(&self, other: &Name) -> std::cmp::Ordering {
        self.text.cmp(&other.text)
    }
}

impl fmt::Debug for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&*self.text, f)
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&*self.text, f)
    }
}

impl From<&str> for Name {
    fn from(text: &str) -> Name {
        Name::new(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_spelling_same_number_and_different_spellings_differ() {
        let a = Name::new("Alpha_name_test");
        let b = Name::from("Alpha_name_test");
        let c = Name::new("alpha_name_test");
        assert_eq!(a, b);
        assert_eq!(a.id(), b.id());
        assert_ne!(a, c);
        assert_eq!(&*a, "Alpha_name_test");
        assert_eq!(format!("{a}"), "Alpha_name_test");
        assert_eq!(format!("{a:?}"), "\"Alpha_name_test\"");
    }

    #[test]
    fn preset_names_have_their_numbers() {
        assert_eq!(PRESET[Name::RAND as usize], "rand");
        assert_eq!(Name::new("rand").id(), Name::RAND);
        assert_ne!(Name::new("Rand").id(), Name::RAND);
    }

    #[test]
    fn names_made_on_other_threads_agree() {
        let here = Name::new("Threaded_name_test");
        let there = std::thread::spawn(|| Name::new("Threaded_name_test"))
            .join()
            .map(|n| n.id())
            .unwrap_or(u32::MAX);
        assert_eq!(here.id(), there);
    }

    #[test]
    fn ordering_is_by_text() {
        let mut v = [
            Name::new("zeta_ord"),
            Name::new("Beta_ord"),
            Name::new("alpha_ord"),
        ];
        v.sort();
        let texts: Vec<&str> = v.iter().map(|n| n.as_str()).collect();
        assert_eq!(texts, ["Beta_ord", "alpha_ord", "zeta_ord"]);
    }
}
