//! The inner loop of the probabilistic update, `P'(q) = [q ∈ S_t] · Σ_n P_{d,n} · P(q − d_n)`,
//! and how it is laid over the cores.
//!
//! A wide belief (4 M cells, the tail of a noisy search) is 16 MB read and 16 MB written,
//! twice this machine's last-level cache, and every source cell is read once per sample
//! (N_d = 20). What the loop does about it, each measured on such windows:
//!
//! - **Registers.** A row is summed [`BLOCK`] columns at a time in registers, the samples in
//!   their order from 0, so every cell gets the sum of the sample-by-sample definition, bit
//!   for bit. The sum loads each source float once and the partial sums never go to memory
//!   (the row-at-a-time sum it replaced loaded and stored them for every sample).
//! - **Eight lanes.** With AVX2 at hand the same code is compiled eight lanes wide: the same
//!   operations per cell in the same order, and no fused multiply-add, so the same bits.
//! - **Skipping.** A block the face does not reach (all zero) is not summed (0 times a
//!   finite sum is the 0 it holds).
//! - **Strips.** The output is summed in strips of [`STRIP`] columns, so the source rows a
//!   strip reads stay in cache between the output rows that read them again.
//! - **Cores.** Bands of 16 rows are dealt to the cores in turn. A face that covers one part
//!   of the window still spreads its work, and the cores read neighbouring source rows, which
//!   they then share in the last-level cache. A contiguous half per core measured slower, and
//!   so did strips sheared along the move. The sums of a cell do not depend on the split.

/// One displacement sample's share of an output row: the source row it reads, the output
/// column of that row's first cell, the sample's weight.
#[derive(Clone, Copy)]
pub(super) struct Tap<'a> {
    pub row: &'a [f32],
    pub ox: usize,
    pub w: f32,
}

/// Output columns summed at a time in registers.
const BLOCK: usize = 32;
/// Columns of the window summed at a time (`STRIP` floats of every source row a sample
/// reads stay in cache while the rows below read them again).
const STRIP: usize = 1024;

/// `out[j] *= Σ_n w_n · row_n[x0 + j − ox_n]` over the taps that reach column `x0 + j`, the sum
/// from 0 in the taps' order. `lo..hi`: the output columns every tap reaches.
fn accumulate(out: &mut [f32], x0: usize, taps: &[Tap], (lo, hi): (usize, usize)) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above); the function is plain safe Rust
            // compiled for it.
            unsafe { accumulate_avx2(out, x0, taps, (lo, hi)) };
            return;
        }
    }
    accumulate_in(out, x0, taps, (lo, hi));
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn accumulate_avx2(out: &mut [f32], x0: usize, taps: &[Tap], span: (usize, usize)) {
    accumulate_in(out, x0, taps, span);
}

#[inline(always)]
fn accumulate_in(out: &mut [f32], x0: usize, taps: &[Tap], (lo, hi): (usize, usize)) {
    for (k, block) in out.chunks_mut(BLOCK).enumerate() {
        // No branch per cell, so that the test vectorises.
        if !block.iter().fold(false, |any, &v| any | (v != 0.0)) {
            continue;
        }
        let c0 = x0 + k * BLOCK;
        let c1 = c0 + block.len();
        let r = if block.len() == BLOCK && lo <= c0 && c1 <= hi { block_sum(taps, c0) } else { edge_sum(taps, c0, c1) };
        for (o, t) in block.iter_mut().zip(r) {
            *o *= t;
        }
    }
}

/// The sum of a block every tap reaches (`lo ≤ c0`, `c0 + BLOCK ≤ hi`), in registers.
#[inline(always)]
fn block_sum(taps: &[Tap], c0: usize) -> [f32; BLOCK] {
    let mut r = [0f32; BLOCK];
    for t in taps {
        let s = t.row.get(c0 - t.ox..).and_then(<[f32]>::first_chunk::<BLOCK>);
        debug_assert!(s.is_some(), "every tap reaches the block");
        if let Some(s) = s {
            for (a, &v) in r.iter_mut().zip(s) {
                *a += t.w * v;
            }
        }
    }
    r
}

/// The sum of a block some taps reach only in part (near the window's sides, or the row's
/// last block).
#[inline(always)]
fn edge_sum(taps: &[Tap], c0: usize, c1: usize) -> [f32; BLOCK] {
    let mut r = [0f32; BLOCK];
    for t in taps {
        let (a, b) = (c0.max(t.ox), c1.min(t.ox + t.row.len()));
        if a < b {
            for (acc, &v) in r[a - c0..b - c0].iter_mut().zip(&t.row[a - t.ox..b - t.ox]) {
                *acc += t.w * v;
            }
        }
    }
    r
}

/// The samples of one update, as the sweep needs them.
pub(super) struct Sweep<'a> {
    /// The source window, `w` cells a row.
    pub src: &'a [f32],
    pub w: usize,
    /// `(ox_n, oy_n, P_{d,n})`: sample n moves source cell `(x, y)` to output `(x + ox, y + oy)`.
    pub samples: Vec<(usize, usize, f32)>,
    /// Output cells a row.
    pub nw: usize,
}

impl Sweep<'_> {
    /// Sums the samples into `rows` (output rows from `first`, each already holding its
    /// cells' shares of the face; a row of `live[i] == false` holds none and is skipped).
    pub fn run(&self, rows: &mut [f32], first: usize, live: &[bool]) {
        let (nw, h) = (self.nw, self.src.len() / self.w.max(1));
        let n = rows.len() / nw.max(1);
        // Each row's taps, and the columns all of them reach.
        let mut taps: Vec<Tap> = Vec::with_capacity(n * self.samples.len());
        let mut index = Vec::with_capacity(n + 1);
        let mut spans = Vec::with_capacity(n);
        index.push(0);
        for i in 0..n {
            let y = first + i;
            if live[i] {
                taps.extend(self.samples.iter().filter_map(|&(ox, oy, w)| {
                    let sy = y.checked_sub(oy).filter(|&sy| sy < h)?;
                    Some(Tap { row: &self.src[sy * self.w..(sy + 1) * self.w], ox, w })
                }));
            }
            let mine = &taps[index[i]..];
            let lo = mine.iter().map(|t| t.ox).max().unwrap_or(0);
            let hi = mine.iter().map(|t| t.ox + t.row.len()).min().unwrap_or(0);
            spans.push((lo, hi));
            index.push(taps.len());
        }
        // A row the face reaches but no sample does holds nothing after the move.
        for (i, row) in rows.chunks_mut(nw).enumerate() {
            if live[i] && index[i] == index[i + 1] {
                row.fill(0.0);
            }
        }
        for x0 in (0..nw).step_by(STRIP) {
            let x1 = (x0 + STRIP).min(nw);
            for (i, row) in rows.chunks_mut(nw).enumerate() {
                let mine = &taps[index[i]..index[i + 1]];
                if !mine.is_empty() {
                    accumulate(&mut row[x0..x1], x0, mine, spans[i]);
                }
            }
        }
    }
}

/// Runs `f(rows, first_row)` on the runs of rows `bounds[k]..bounds[k + 1]` of `p` (rows of
/// `w` cells), run `k` on core `k % threads` (this thread taking core 0's), and returns the
/// results in the runs' order.
pub(super) fn par_rows<R: Send>(
    p: &mut [f32],
    w: usize,
    bounds: &[usize],
    threads: usize,
    f: impl Fn(&mut [f32], usize) -> Vec<R> + Sync,
) -> Vec<R> {
    let threads = threads.max(1);
    let mut shares: Vec<Vec<(usize, &mut [f32])>> = (0..threads).map(|_| Vec::new()).collect();
    let mut rest = p;
    for (k, pair) in bounds.windows(2).enumerate() {
        let (run, tail) = std::mem::take(&mut rest).split_at_mut((pair[1] - pair[0]) * w);
        shares[k % threads].push((pair[0], run));
        rest = tail;
    }
    let f = &f;
    let work = move |share: Vec<(usize, &mut [f32])>| -> Vec<Vec<R>> {
        share.into_iter().map(|(first, run)| f(run, first)).collect()
    };
    let mut shares = shares.into_iter();
    let own = shares.next().unwrap_or_default();
    let mut done: Vec<std::vec::IntoIter<Vec<R>>> = std::thread::scope(|scope| {
        let others: Vec<_> = shares.map(|share| scope.spawn(move || work(share))).collect();
        let mut done = vec![work(own).into_iter()];
        done.extend(others.into_iter().map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)).into_iter()));
        done
    });
    let runs = bounds.len().saturating_sub(1);
    let mut out = Vec::new();
    for k in 0..runs {
        if let Some(r) = done.get_mut(k % threads).and_then(|d| d.next()) {
            out.extend(r);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    /// The sum of one cell, sample by sample: the definition the kernel must match bit for bit.
    fn reference(out: &mut [f32], x0: usize, taps: &[Tap]) {
        for (j, o) in out.iter_mut().enumerate() {
            let c = x0 + j;
            let mut acc = 0f32;
            for t in taps {
                if c >= t.ox && c < t.ox + t.row.len() {
                    acc += t.w * t.row[c - t.ox];
                }
            }
            *o *= acc;
        }
    }

    #[test]
    fn the_kernel_is_the_cell_by_cell_sum_on_every_path() {
        let mut rng = Rng::new(3);
        for case in 0..300 {
            let w = 1 + rng.below(300);
            let rows: Vec<Vec<f32>> =
                (0..1 + rng.below(25)).map(|_| (0..w).map(|_| rng.range(0.0, 1.0) as f32).collect()).collect();
            let taps: Vec<Tap> =
                rows.iter().map(|r| Tap { row: r, ox: rng.below(120), w: rng.range(0.0, 0.2) as f32 }).collect();
            let lo = taps.iter().map(|t| t.ox).max().unwrap_or(0);
            let hi = taps.iter().map(|t| t.ox + t.row.len()).min().unwrap_or(0);
            let n = 1 + rng.below(500);
            let x0 = rng.below(100);
            // The face's shares: zero runs (skipped blocks), ones and fractions.
            let face: Vec<f32> = (0..n)
                .map(|j| match (j / 40 + case) % 3 {
                    0 => 0.0,
                    1 => 1.0,
                    _ => rng.range(0.0, 1.0) as f32,
                })
                .collect();
            let mut want = face.clone();
            reference(&mut want, x0, &taps);
            let mut plain = face.clone();
            accumulate_in(&mut plain, x0, &taps, (lo, hi));
            let mut fast = face.clone();
            accumulate(&mut fast, x0, &taps, (lo, hi));
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&plain), bits(&want), "case {case}: the portable kernel");
            assert_eq!(bits(&fast), bits(&want), "case {case}: the kernel this CPU runs");
        }
    }

    #[test]
    fn rows_are_dealt_to_the_cores_and_the_results_come_back_in_order() {
        let (w, h) = (3, 37);
        for threads in 1..=5 {
            for bounds in [vec![0, 37], vec![0, 16, 32, 37], vec![0, 1, 2, 20, 36, 37], (0..=37).collect::<Vec<_>>()] {
                let mut p = vec![0f32; w * h];
                let out = par_rows(&mut p, w, &bounds, threads, |rows, first| {
                    rows.chunks_mut(w)
                        .enumerate()
                        .map(|(i, row)| {
                            row.fill((first + i) as f32);
                            first + i
                        })
                        .collect()
                });
                assert_eq!(out, (0..h).collect::<Vec<_>>(), "{threads} cores, runs {bounds:?}");
                assert!(p.chunks(w).enumerate().all(|(y, row)| row.iter().all(|&v| v == y as f32)));
            }
        }
    }
}
