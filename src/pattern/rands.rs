//! POV-Ray's table of pattern random numbers (`PatternRands`), used by `cells` and `crackle`.
//!
//! POV-Ray fills a table of 32768 doubles in [0, 1) from a default-seeded 32-bit Mersenne Twister
//! (boost's `mt19937`, seed 5489, through `uniform_real`: `u / 2^32`) and indexes it with lattice
//! hashes modulo the table size. The generator is the standard MT19937, written out here.

use std::sync::OnceLock;

const COUNT: usize = 32768;

/// Standard MT19937 (32-bit).
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Mt19937 {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            state[i] = 1812433253u32
                .wrapping_mul(state[i - 1] ^ (state[i - 1] >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn next_u32(&mut self) -> u32 {
        if self.index >= 624 {
            for i in 0..624 {
                let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
                let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_b0df;
                }
                self.state[i] = v;
            }
            self.index = 0;
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }
}

fn table() -> &'static [f64] {
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut mt = Mt19937::new(5489);
        (0..COUNT)
            .map(|_| mt.next_u32() as f64 / 4294967296.0)
            .collect()
    })
}

/// `PatternRands(seed)`: the table entry at `seed` modulo 32768.
pub fn pattern_rand(seed: usize) -> f64 {
    table()[seed % COUNT]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mt19937_matches_the_reference_sequence() {
        // The 10000th output of a default-seeded MT19937 is 4123659995 (C++11 [rand.predef]).
        let mut mt = Mt19937::new(5489);
        let mut v = 0;
        for _ in 0..10000 {
            v = mt.next_u32();
        }
        assert_eq!(v, 4123659995);
    }
}
