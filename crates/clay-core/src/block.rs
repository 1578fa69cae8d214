//! The per-block redistribution of SPEC §2 for any block: up to 8 members
//! (in-lattice, free cells) given by count, in increasing local index. The
//! rules' arithmetic is [`crate::arith`]'s, shared with `full_block` and
//! `lanes`, on [`Scalar`] words with a member mask.
//!
//! The hash that picks the chosen acceptor is computed only when a
//! remainder must be placed, since a zero remainder makes the choice
//! irrelevant (same bits either way): these blocks are the rare shapes
//! (walls, tools, clipped corners), so the branch is cheaper than the hash.

use crate::arith::{self, Scalar, mod_small};
use crate::rule::{Params, Rule};

/// Members of one block: masses in increasing local index order.
pub(crate) const MAX_MEMBERS: usize = 8;

/// Redistributes mass among the `count` members in `m` (increasing local
/// index; the rest of `m` is ignored and left as it is). `hash` gives the
/// block's hash on demand. Returns whether any member's mass changed.
#[inline(always)]
pub(crate) fn redistribute(p: &Params, m: &mut [u32; MAX_MEMBERS], count: usize, hash: impl FnOnce() -> u64) -> bool {
    match p.rule {
        Rule::Arata => members::<{ Rule::Arata as u8 }>(p, m, count, hash),
        Rule::Bingham => members::<{ Rule::Bingham as u8 }>(p, m, count, hash),
        Rule::Sorted => members::<{ Rule::Sorted as u8 }>(p, m, count, hash),
        Rule::Prorata => members::<{ Rule::Prorata as u8 }>(p, m, count, hash),
    }
}

#[inline(always)]
fn members<const RULE: u8>(p: &Params, m: &mut [u32; MAX_MEMBERS], count: usize, hash: impl FnOnce() -> u64) -> bool {
    // Non-members hold 0 and are masked out of the counts (`arith::apply`).
    let member: [Scalar; MAX_MEMBERS] = std::array::from_fn(|k| Scalar(0u64.wrapping_sub((k < count) as u64)));
    let c: [Scalar; MAX_MEMBERS] = std::array::from_fn(|k| Scalar(if k < count { m[k] as u64 } else { 0 }));
    let Some(classes) = arith::classify::<Scalar, MAX_MEMBERS, true>(p, &c, &member) else {
        return false;
    };
    let Some((mut out, rem)) = arith::apply::<Scalar, MAX_MEMBERS, RULE, true>(p, &c, &member, &classes) else {
        return false;
    };
    if rem.0 != 0 {
        let rank = mod_small(hash(), classes.count);
        arith::place_remainder(&mut out, &classes.acc, rem, Scalar(rank as u64));
    }
    for (mk, g) in m.iter_mut().zip(out).take(count) {
        *mk = g.0 as u32;
    }
    true
}
