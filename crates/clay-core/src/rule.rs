//! The redistribution rules and their parameters (SPEC §2).

use crate::error::{ClayError, Result};
use std::fmt;
use std::str::FromStr;

/// One of the four redistribution rules of SPEC §2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Rule {
    /// Rule 0: Arata's α rule.
    Arata,
    /// Rule 1: Bingham-like; donors end at T.
    Bingham,
    /// Rule 2: absorbance sorted.
    Sorted,
    /// Rule 3: pro-rata of absorbance.
    Prorata,
}

impl Rule {
    pub const ALL: [Rule; 4] = [Rule::Arata, Rule::Bingham, Rule::Sorted, Rule::Prorata];

    pub fn name(self) -> &'static str {
        match self {
            Rule::Arata => "arata",
            Rule::Bingham => "bingham",
            Rule::Sorted => "sorted",
            Rule::Prorata => "prorata",
        }
    }

    /// The rule's number in SPEC §2.
    pub fn number(self) -> u32 {
        self as u32
    }

    pub fn from_number(n: u32) -> Option<Rule> {
        Rule::ALL.get(n as usize).copied()
    }
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Rule {
    type Err = ClayError;
    fn from_str(s: &str) -> Result<Rule> {
        let s = s.trim().to_ascii_lowercase();
        Rule::ALL.into_iter().find(|r| r.name() == s || r.number().to_string() == s).ok_or_else(|| {
            ClayError::param("rule", format!("unknown rule `{s}` (known: arata, bingham, sorted, prorata)"))
        })
    }
}

/// Alpha of Arata's rule in Q16 fixed point, `1 ..= 65535`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AlphaQ16(u32);

impl AlphaQ16 {
    pub fn new(q16: u32) -> Result<AlphaQ16> {
        if (1..=65535).contains(&q16) {
            Ok(AlphaQ16(q16))
        } else {
            Err(ClayError::param("alpha", format!("Q16 alpha {q16} is outside 1..=65535")))
        }
    }

    /// `a = ⌊alpha·65536 + 0.5⌋`, which must land in `1..=65535`.
    pub fn from_real(alpha: f64) -> Result<AlphaQ16> {
        if !alpha.is_finite() {
            return Err(ClayError::param("alpha", format!("{alpha} is not a finite number")));
        }
        let q = (alpha * 65536.0 + 0.5).floor();
        if !(1.0..=65535.0).contains(&q) {
            return Err(ClayError::param(
                "alpha",
                format!("{alpha} maps to Q16 {q}, outside 1..=65535 (alpha must lie in about [0.0000153, 0.99999])"),
            ));
        }
        Ok(AlphaQ16(q as u32))
    }

    pub fn q16(self) -> u32 {
        self.0
    }
}

impl Default for AlphaQ16 {
    /// alpha = 0.5 ([`crate::defaults::ALPHA`]).
    fn default() -> Self {
        AlphaQ16(32768)
    }
}

/// Thresholds below this are *small*: the eight-lane groups run the rules
/// only on them (their exactness argument, in `kernel`, needs it; a single
/// block's `block::One` is exact for any threshold): with
/// `T < 2^20`, a block's absorbance is below `8·T < 2^23` and a pro-rata
/// numerator `E·(T−m)` below `2^32·2^20 = 2^52`, exact in `f64`.
pub const SMALL_THRESHOLD: u32 = 1 << 20;

/// Everything a step needs besides the lattice: validated once, then passed
/// by value into the hot loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Params {
    pub rule: Rule,
    pub threshold: u32,
    pub alpha: AlphaQ16,
    pub seed: u64,
}

impl Params {
    /// Alpha and seed at their defaults ([`crate::defaults`]).
    pub fn new(rule: Rule, threshold: u32) -> Params {
        Params { rule, threshold, alpha: AlphaQ16::default(), seed: crate::defaults::SEED }
    }
    pub fn with_alpha(self, alpha: AlphaQ16) -> Params {
        Params { alpha, ..self }
    }
    pub fn with_seed(self, seed: u64) -> Params {
        Params { seed, ..self }
    }
}

/// `splitmix64`'s increment and its two multipliers (SPEC §2), named once
/// for it and for its vector forms (`crate::simd`).
pub(crate) const SPLITMIX_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;
pub(crate) const SPLITMIX_MUL: [u64; 2] = [0xBF58_476D_1CE4_E5B9, 0x94D0_49BB_1331_11EB];

/// SPEC §2's mixing function.
#[inline(always)]
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(SPLITMIX_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(SPLITMIX_MUL[0]);
    z = (z ^ (z >> 27)).wrapping_mul(SPLITMIX_MUL[1]);
    z ^ (z >> 31)
}

/// The hash that picks the acceptor receiving a remainder:
/// `splitmix64(seed ^ splitmix64(step ^ splitmix64(key)))`.
#[inline(always)]
pub fn block_hash(seed: u64, step: u64, key: u64) -> u64 {
    splitmix64(seed ^ splitmix64(step ^ splitmix64(key)))
}

#[cfg(test)]
mod tests {
    use super::AlphaQ16;

    #[test]
    fn the_default_alpha_is_its_q16_form() {
        assert_eq!(AlphaQ16::from_real(crate::defaults::ALPHA).unwrap(), AlphaQ16::default());
    }
}
