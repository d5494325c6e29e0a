//! Where the sampled projections accumulate: in the caller's output buffer itself, so the
//! stack stays small whatever `lmax` and the channel count are, and every sample, pixel or
//! ring is visited once per pass instead of once per fixed-size block of outputs.
//!
//! Outputs are `q = c (lmax+1)^2 + k` (channel-major, ACN within a channel). A **pass**
//! covers the outputs of channels `c0..c1` and orders `a <= |m| < b`; a producer visits its
//! items (samples, image rows, texels) and, for each, calls [`Sink::add`] for the pass's
//! outputs in the **canonical order**: `m` ascending from `a`, then `l` from `m` to `lmax`,
//! then `+m` before `-m` (just `m` for `m = 0`), then the channel. A producer may skip
//! nothing: the f32 sinks find their second word by counting calls.
//!
//! - f64 outputs: one pass over everything, each output summed in its own f64 slot.
//! - f32 outputs: an f32 slot holds too few bits for a long sum, so each output of a pass
//!   is a pair `hi + lo` of f32 (about 48 significant bits): `hi` in the output's own slot
//!   and `lo` in the slot of an output of a later pass, which is free until then. A pass has
//!   at most [`GROUP`] channels: groups of channels in turn while more than `GROUP` are
//!   left (all orders; the later channels hold the `lo` words), then, for the last group,
//!   ranges of orders `[a, b)` with no more outputs than the orders `>= b` that hold their
//!   `lo` words, and the last (at most [`STACK`]) outputs summed in f64 on the stack. About
//!   `channels / GROUP + 2 log2(lmax)` passes, each order of each channel in exactly one.
//!
//! Each update of a pair rounds twice (`hi` to f32, then the remainder to f32), so a sum of
//! `n` terms is within about `n 2^-48` of its magnitude, against `2^-53 n` for f64 sums:
//! both far below the final rounding to f32.

use crate::real::Real;

/// Outputs summed in f64 on the stack by the last f32 pass.
pub(super) const STACK: usize = 64;

/// The most channels an f32 pass has (a producer can keep that many in registers).
pub(super) const GROUP: usize = 4;

/// A set of outputs: channels `c0..c1`, orders `a <= |m| < b`, all bands `|m| <= l <= lmax`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Block {
    pub c0: usize,
    pub c1: usize,
    pub a: usize,
    pub b: usize,
}

/// How a pass sums its outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Kind {
    /// In the output slots themselves (f64 outputs).
    Direct,
    /// Pairs of f32: `lo` words in the slots of `free` (outputs of later passes).
    Pairs { free: Block },
    /// In f64 on the stack (at most [`STACK`] outputs).
    Stack,
}

/// One pass: the outputs it produces and how.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Pass {
    pub block: Block,
    pub kind: Kind,
}

/// Whether `T` sums in its own slots (f64) rather than in pairs (f32).
#[inline(always)]
pub(super) fn wide<T: Real>() -> bool {
    T::EPSILON.to_f64() < 1e-10
}

/// Outputs of orders `a <= |m| < b` in one channel of bands `0..=lmax` (`b <= lmax + 1`).
pub(super) fn order_count(lmax: usize, a: usize, b: usize) -> usize {
    // Orders >= a: (lmax + 1 - a)^2 + ... ; count(>= a) = sum_{m >= a} (m == 0 ? L+1 : 2(L+1-m)).
    let ge = |a: usize| -> usize {
        if a > lmax {
            0
        } else if a == 0 {
            (lmax + 1) * (lmax + 1)
        } else {
            (lmax + 1 - a) * (lmax + 2 - a)
        }
    };
    ge(a) - ge(b)
}

/// The passes that produce every output of `channels` channels of bands `0..=lmax`, in
/// order; `wide` for f64 outputs (one direct pass).
pub(super) fn plan(lmax: usize, channels: usize, wide: bool) -> Plan {
    Plan {
        lmax,
        wide,
        next: Some(Block {
            c0: 0,
            c1: channels,
            a: 0,
            b: lmax + 1,
        }),
    }
}

/// The iterator of [`plan`]: `next` is what remains to produce.
pub(super) struct Plan {
    lmax: usize,
    wide: bool,
    next: Option<Block>,
}

impl Iterator for Plan {
    type Item = Pass;

    fn next(&mut self) -> Option<Pass> {
        let rest = self.next?;
        let lmax = self.lmax;
        if self.wide {
            self.next = None;
            return Some(Pass {
                block: rest,
                kind: Kind::Direct,
            });
        }
        let group = rest.c1 - rest.c0;
        if group > GROUP {
            // A few channels (all orders); the later channels hold their lo words.
            let take = GROUP.min(group / 2);
            let block = Block {
                c1: rest.c0 + take,
                ..rest
            };
            let free = Block {
                c0: rest.c0 + take,
                ..rest
            };
            self.next = Some(free);
            return Some(Pass {
                block,
                kind: Kind::Pairs { free },
            });
        }
        if group * order_count(lmax, rest.a, rest.b) <= STACK {
            self.next = None;
            return Some(Pass {
                block: rest,
                kind: Kind::Stack,
            });
        }
        // The largest b with count(a..b) <= count(b..): at least a + 1, since more than
        // STACK / GROUP outputs a channel are left (so lmax - a >= 3).
        let mut b = rest.a + 1;
        while b < lmax && order_count(lmax, rest.a, b + 1) <= order_count(lmax, b + 1, lmax + 1) {
            b += 1;
        }
        let block = Block { b, ..rest };
        let free = Block { a: b, ..rest };
        self.next = Some(free);
        Some(Pass {
            block,
            kind: Kind::Pairs { free },
        })
    }
}

/// Walks the slots of a [`Block`] in a fixed order (channel, band, then `m`), one slot per
/// call of [`Cursor::take`].
#[derive(Clone, Copy)]
pub(super) struct Cursor {
    n: usize,
    lmax: usize,
    block: Block,
    c: usize,
    l: usize,
    /// The second run of band `l` (`m >= a`) is next; the first is `m <= -a`.
    second: bool,
    q: usize,
    end: usize,
}

impl Cursor {
    fn new(lmax: usize, block: Block) -> Self {
        let mut c = Cursor {
            n: (lmax + 1) * (lmax + 1),
            lmax,
            block,
            c: block.c0,
            l: block.a,
            second: false,
            q: 0,
            end: 0,
        };
        c.open();
        c
    }

    /// Sets `q..end` to the current run (bands past `b - 1` keep only `|m| < b`).
    fn open(&mut self) {
        let (l, a) = (self.l, self.block.a);
        let top = l.min(self.block.b.saturating_sub(1));
        let base = self.c * self.n + l * l + l;
        if a == 0 {
            // One run, -top..=top.
            self.q = base - top;
            self.end = base + top + 1;
            self.second = true;
        } else if !self.second {
            self.q = base - top;
            self.end = base - a + 1;
        } else {
            self.q = base + a;
            self.end = base + top + 1;
        }
    }

    /// The next slot.
    #[inline(always)]
    fn take(&mut self) -> usize {
        let q = self.q;
        self.q += 1;
        if self.q >= self.end {
            self.advance();
        }
        q
    }

    #[inline(never)]
    fn advance(&mut self) {
        if !self.second {
            self.second = true;
        } else {
            self.second = false;
            self.l += 1;
            if self.l > self.lmax {
                self.l = self.block.a;
                self.c += 1;
            }
        }
        self.open();
    }
}

/// A position in a pass's sequence of outputs ([`Sink::mark`]).
#[derive(Clone, Copy)]
pub(super) enum Mark {
    None,
    Cursor(Cursor),
    Index(usize),
}

/// The outputs of a pass, summed as its [`Kind`] says: one type per kind, so that a
/// producer is compiled once per kind and its inner loop holds no dispatch.
pub(super) trait Sink {
    /// Whether the sums are formed exactly as a plain f64 sum in item order (the direct
    /// sums), so that a producer that wants the same bits must add item by item; the pairs
    /// and the stack sums may take a group of items' terms added in f64 first.
    const IN_ORDER: bool;
    /// Adds `x` to output `q`, the next output of the pass in the canonical order.
    fn add(&mut self, q: usize, x: f64);
    /// Where the next [`add`](Self::add) goes, to come back to with [`seek`](Self::seek):
    /// a producer that visits an item's orders in blocks, interleaved with other items,
    /// marks the start of each block.
    fn mark(&self) -> Mark;
    /// Goes back to a [`mark`](Self::mark) of this sink.
    fn seek(&mut self, mark: Mark);
    /// Starts an item: the next [`add`](Self::add) is the pass's first output.
    fn begin(&mut self);
}

/// What a projection does in one pass: visit every item and add its share of the
/// outputs of `block` to `sink` (all of them, in the canonical order, for each item).
pub(super) trait Produce<T> {
    fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S);
}

/// Sets every output of `channels` channels of bands `0..=lmax` in `out` (exactly that
/// long) to the sum `producer` forms, pass by pass.
pub(super) fn run<T: Real>(
    lmax: usize,
    channels: usize,
    out: &mut [T],
    producer: &mut impl Produce<T>,
) {
    for pass in plan(lmax, channels, wide::<T>()) {
        let block = pass.block;
        for_each_slot(lmax, block, |q| {
            if let Some(o) = out.get_mut(q) {
                *o = T::ZERO;
            }
        });
        match pass.kind {
            Kind::Direct => producer.produce(lmax, block, &mut Direct(&mut *out)),
            Kind::Pairs { free } => {
                let count = block_len(lmax, block);
                let start = Cursor::new(lmax, free);
                let mut lo = start;
                for _ in 0..count {
                    if let Some(o) = out.get_mut(lo.take()) {
                        *o = T::ZERO;
                    }
                }
                let mut sink = Pairs {
                    out: &mut *out,
                    lo: start,
                    start,
                };
                producer.produce(lmax, block, &mut sink);
                let mut lo = start;
                for_each_canonical(lmax, block, |q| {
                    let p = lo.take();
                    if let (Some(h), Some(l)) = (out.get(q).copied(), out.get(p).copied()) {
                        if let Some(o) = out.get_mut(q) {
                            *o = T::from_f64(h.to_f64() + l.to_f64());
                        }
                    }
                });
            }
            Kind::Stack => {
                let mut sink = Stack {
                    acc: [0.0; STACK],
                    i: 0,
                };
                producer.produce(lmax, block, &mut sink);
                let mut i = 0;
                for_each_canonical(lmax, block, |q| {
                    if let (Some(o), Some(&a)) = (out.get_mut(q), sink.acc.get(i)) {
                        *o = T::from_f64(a);
                    }
                    i += 1;
                });
            }
        }
    }
}

/// Whether [`run`] keeps every output of `channels` channels of bands `0..=lmax` in `T`'s
/// range: for each output, the magnitudes of the terms `producer` adds to it sum to at most
/// half the largest finite `T`, so no partial sum (in its slot, as a pair of f32 or on the
/// stack) and no result can leave the range, whatever the order of the sums. Nothing is
/// written: the producer runs once per window of [`STACK`] outputs of one channel (a few
/// orders at a time, or part of one order), about `channels (lmax+1)^2 / STACK + 2 lmax`
/// runs, each for its orders only.
pub(super) fn in_range<T: Real>(
    lmax: usize,
    channels: usize,
    producer: &mut impl Produce<T>,
) -> bool {
    let limit = 0.5 * crate::range::max::<T>();
    for c in 0..channels {
        let mut a = 0;
        while a <= lmax {
            // The most orders from a whose outputs fit one window, at least one.
            let mut b = a + 1;
            while b <= lmax && order_count(lmax, a, b + 1) <= STACK {
                b += 1;
            }
            let block = Block {
                c0: c,
                c1: c + 1,
                a,
                b,
            };
            let len = block_len(lmax, block);
            let mut from = 0;
            while from < len {
                let mut sink = Magnitudes {
                    acc: [0.0; STACK],
                    i: 0,
                    from,
                };
                producer.produce(lmax, block, &mut sink);
                // NaN (a term that was not finite) fails too.
                if !sink.acc.iter().all(|&m| m <= limit) {
                    return false;
                }
                from += STACK;
            }
            a = b;
        }
    }
    true
}

/// The sums of the magnitudes of the terms of outputs `from..from + STACK` of a pass (in
/// the canonical order), for [`in_range`]; the pass's other outputs are counted, not kept.
/// In order: the terms one by one, never a group's sum, which could hide a large term.
struct Magnitudes {
    acc: [f64; STACK],
    i: usize,
    from: usize,
}

impl Sink for Magnitudes {
    const IN_ORDER: bool = true;
    #[inline(always)]
    fn add(&mut self, _: usize, x: f64) {
        if let Some(a) = self
            .i
            .checked_sub(self.from)
            .and_then(|j| self.acc.get_mut(j))
        {
            *a += x.abs();
        }
        self.i += 1;
    }
    #[inline(always)]
    fn mark(&self) -> Mark {
        Mark::Index(self.i)
    }
    #[inline(always)]
    fn seek(&mut self, mark: Mark) {
        if let Mark::Index(j) = mark {
            self.i = j;
        }
    }
    #[inline(always)]
    fn begin(&mut self) {
        self.i = 0;
    }
}

/// f64 outputs, each summed in its own slot.
pub(super) struct Direct<'a, T>(&'a mut [T]);

impl<T: Real> Sink for Direct<'_, T> {
    const IN_ORDER: bool = true;
    #[inline(always)]
    fn add(&mut self, q: usize, x: f64) {
        if let Some(o) = self.0.get_mut(q) {
            *o = T::from_f64(o.to_f64() + x);
        }
    }
    #[inline(always)]
    fn mark(&self) -> Mark {
        Mark::None
    }
    #[inline(always)]
    fn seek(&mut self, _: Mark) {}
    #[inline(always)]
    fn begin(&mut self) {}
}

/// f32 outputs as pairs `hi + lo`: `hi` in the output's slot, `lo` in the next slot of the
/// pass's free block.
pub(super) struct Pairs<'a, T> {
    out: &'a mut [T],
    lo: Cursor,
    start: Cursor,
}

impl<T: Real> Sink for Pairs<'_, T> {
    const IN_ORDER: bool = false;
    #[inline(always)]
    fn add(&mut self, q: usize, x: f64) {
        let p = self.lo.take();
        let (Some(h), Some(l)) = (self.out.get(q).copied(), self.out.get(p).copied()) else {
            return;
        };
        // hi + lo is exact in f64 (lo is below half an f32 ulp of hi).
        let v = (h.to_f64() + l.to_f64()) + x;
        let h = T::from_f64(v);
        if let Some(o) = self.out.get_mut(q) {
            *o = h;
        }
        if let Some(o) = self.out.get_mut(p) {
            *o = T::from_f64(v - h.to_f64());
        }
    }
    #[inline(always)]
    fn mark(&self) -> Mark {
        Mark::Cursor(self.lo)
    }
    #[inline(always)]
    fn seek(&mut self, mark: Mark) {
        if let Mark::Cursor(c) = mark {
            self.lo = c;
        }
    }
    #[inline(always)]
    fn begin(&mut self) {
        self.lo = self.start;
    }
}

/// The last outputs of an f32 plan, in f64 on the stack.
pub(super) struct Stack {
    acc: [f64; STACK],
    i: usize,
}

impl Sink for Stack {
    const IN_ORDER: bool = false;
    #[inline(always)]
    fn add(&mut self, _: usize, x: f64) {
        if let Some(a) = self.acc.get_mut(self.i) {
            *a += x;
        }
        self.i += 1;
    }
    #[inline(always)]
    fn mark(&self) -> Mark {
        Mark::Index(self.i)
    }
    #[inline(always)]
    fn seek(&mut self, mark: Mark) {
        if let Mark::Index(j) = mark {
            self.i = j;
        }
    }
    #[inline(always)]
    fn begin(&mut self) {
        self.i = 0;
    }
}

/// The number of outputs of `block`.
pub(super) fn block_len(lmax: usize, block: Block) -> usize {
    (block.c1 - block.c0) * order_count(lmax, block.a, block.b.min(lmax + 1))
}

/// Calls `f(q)` for every output of `block`, in slot order.
fn for_each_slot(lmax: usize, block: Block, mut f: impl FnMut(usize)) {
    let count = block_len(lmax, block);
    if count == 0 {
        return;
    }
    let mut cur = Cursor::new(lmax, block);
    for _ in 0..count {
        f(cur.take());
    }
}

/// Calls `f(q)` for every output of `block` in the canonical order (module docs).
pub(super) fn for_each_canonical(lmax: usize, block: Block, mut f: impl FnMut(usize)) {
    let n = (lmax + 1) * (lmax + 1);
    for m in block.a..block.b.min(lmax + 1) {
        for l in m..=lmax {
            let k = l * l + l;
            for c in block.c0..block.c1 {
                f(c * n + k + m);
            }
            if m > 0 {
                for c in block.c0..block.c1 {
                    f(c * n + k - m);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    extern crate std;
    use std::vec;
    use std::vec::Vec;

    /// Every output is produced by exactly one pass; each pair pass's lo words lie in
    /// outputs of later passes, and there are enough of them.
    #[test]
    fn passes_cover_every_output_once() {
        for (lmax, channels) in [
            (0, 1),
            (1, 1),
            (2, 3),
            (7, 1),
            (8, 1),
            (8, 3),
            (16, 5),
            (64, 3),
            (40, 1),
            (3, 9),
        ] {
            let n = (lmax + 1) * (lmax + 1);
            let mut owner = vec![usize::MAX; n * channels];
            let passes: Vec<Pass> = plan(lmax, channels, false).collect();
            for (i, p) in passes.iter().enumerate() {
                let mut seen = 0;
                for_each_canonical(lmax, p.block, |q| {
                    assert_eq!(owner[q], usize::MAX, "lmax {lmax} ch {channels}: {q} twice");
                    owner[q] = i;
                    seen += 1;
                });
                assert_eq!(seen, block_len(lmax, p.block));
                let mut slots = 0;
                for_each_slot(lmax, p.block, |q| {
                    assert_eq!(owner[q], i);
                    slots += 1;
                });
                assert_eq!(slots, seen);
                match p.kind {
                    Kind::Pairs { free } => {
                        assert!(block_len(lmax, free) >= seen, "{p:?}");
                        for_each_slot(lmax, free, |q| assert_eq!(owner[q], usize::MAX));
                    }
                    Kind::Stack => assert!(seen <= STACK),
                    Kind::Direct => unreachable!(),
                }
            }
            assert!(
                owner.iter().all(|&o| o != usize::MAX),
                "lmax {lmax} ch {channels}"
            );
            assert!(passes.len() <= 16, "lmax {lmax}: {} passes", passes.len());
        }
        let direct: Vec<Pass> = plan(9, 4, true).collect();
        assert_eq!(direct.len(), 1);
    }

    /// Pairs sum to about 48 bits: 2 10^4 items of mixed sign and size, against f64.
    #[test]
    fn pair_sums_are_f64_grade() {
        struct Terms {
            s: u64,
            want: Vec<f64>,
        }
        impl Produce<f32> for Terms {
            fn produce<S: Sink>(&mut self, lmax: usize, block: Block, sink: &mut S) {
                for _ in 0..20_000 {
                    sink.begin();
                    for_each_canonical(lmax, block, |q| {
                        self.s = self
                            .s
                            .wrapping_mul(6364136223846793005)
                            .wrapping_add(1442695040888963407);
                        let x = ((self.s >> 11) as f64 / (1u64 << 53) as f64 - 0.3)
                            * (1.0 + (q % 7) as f64);
                        self.want[q] += x;
                        sink.add(q, x);
                    });
                }
            }
        }
        for (lmax, channels) in [(9, 1), (12, 3)] {
            let n = (lmax + 1) * (lmax + 1) * channels;
            let mut t = Terms {
                s: 1,
                want: vec![0.0; n],
            };
            let mut out = vec![f32::NAN; n];
            run(lmax, channels, &mut out, &mut t);
            for (q, (&got, &want)) in out.iter().zip(&t.want).enumerate() {
                let err = (got as f64 - want).abs();
                assert!(
                    err <= 0.6 * f32::EPSILON as f64 * want.abs() + 1e-9,
                    "q {q}: {got} vs {want}"
                );
            }
        }
    }
}
