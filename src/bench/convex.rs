//! Convex pieces for [`super::bound`]'s recursion: a staircase's convex minorant, and the
//! least sum of several convex functions over the splits of a mass under caps.

/// `min Σ_g φ(m_g)` with `Σ_g m_g = rest`, `0 ≤ m_g ≤ caps[g]`, for the convex `φ`: the
/// children fill to a common level `t`, the regions smaller than it full.
#[cfg(test)]
pub(super) fn water(phi: &Minorant, caps: &[f64], rest: f64) -> f64 {
    if rest <= 0.0 {
        return 0.0;
    }
    let mut left = rest;
    let mut sum = 0.0;
    for (j, &c) in caps.iter().enumerate() {
        let open = (caps.len() - j) as f64;
        if c * open >= left {
            return sum + open * phi.at(left / open);
        }
        left -= c;
        sum += phi.at(c);
    }
    f64::INFINITY // the caps cannot hold the rest (no base region)
}

/// The convex minorant of the staircase `x ↦ f[⌊x / step⌋]` on `[0, f.len() · step)`: the
/// lower hull of `(0, f[0])` and `((i + 1) · step, f[i])`.
pub(super) struct Minorant {
    pub(super) points: Vec<(f64, f64)>,
}

impl Minorant {
    pub(super) fn of(f: &[f64], step: f64) -> Minorant {
        let mut points: Vec<(f64, f64)> = Vec::with_capacity(f.len() + 1);
        let all = std::iter::once((0.0, f.first().copied().unwrap_or(0.0)))
            .chain(f.iter().enumerate().map(|(i, &v)| ((i + 1) as f64 * step, v)));
        for p in all {
            while points.len() >= 2 {
                let (a, b) = (points[points.len() - 2], points[points.len() - 1]);
                // b lies on or above the segment a–p: not on the lower hull.
                if (b.1 - a.1) * (p.0 - a.0) >= (p.1 - a.1) * (b.0 - a.0) {
                    points.pop();
                } else {
                    break;
                }
            }
            points.push(p);
        }
        Minorant { points }
    }

    #[cfg(test)]
    pub(super) fn at(&self, x: f64) -> f64 {
        let pts = &self.points;
        let i = pts.partition_point(|p| p.0 <= x);
        match (i.checked_sub(1).map(|k| pts[k]), pts.get(i)) {
            (Some(a), Some(b)) => a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0),
            (Some(a), None) => a.1,
            (None, Some(b)) => b.1,
            (None, None) => 0.0,
        }
    }
}

/// The pieces of several convex functions (each rising from 0 at 0, cut at its cap), cheapest
/// slope first: `min Σ_k φ_k(m_k)` over `Σ m_k = rest`, `0 ≤ m_k ≤ cap_k`, and each group's
/// `Σ_{k in it} m_k ≤ left`, takes the cheapest `rest` of them, each piece as far as its
/// groups have room (a convex function's pieces come in rising slope, so the cheapest first is
/// a feasible split; caps on a laminar family of sets make a polymatroid, over which the
/// cheapest-first choice is the least sum of separable convex functions: Fujishige's greedy).
pub(super) struct Slopes {
    pieces: Vec<(f64, f64)>,
}

impl Slopes {
    /// The pieces of `functions` (each with its cap), under `rooms`: a laminar family of sets
    /// of them (`members[k]` for the k-th function), each with the most they hold together.
    pub(super) fn of<'a>(
        functions: impl Iterator<Item = (&'a Minorant, &'a f64)>,
        mut rooms: Vec<(f64, &[bool])>,
    ) -> Slopes {
        let mut pieces: Vec<(f64, f64, usize)> = Vec::new();
        for (k, (phi, &cap)) in functions.enumerate() {
            let mut used = 0.0;
            for w in phi.points.windows(2) {
                let dx = w[1].0 - w[0].0;
                if dx <= 0.0 || used >= cap {
                    continue;
                }
                let len = dx.min(cap - used);
                pieces.push(((w[1].1 - w[0].1) / dx, len, k));
                used += len;
            }
        }
        pieces.sort_by(|a, b| a.0.total_cmp(&b.0));
        let pieces = pieces
            .into_iter()
            .filter_map(|(slope, len, k)| {
                let mine = |r: &&mut (f64, &[bool])| r.1.get(k).copied().unwrap_or(false);
                let room = rooms.iter_mut().filter(mine).fold(len, |a, r| a.min(r.0)).max(0.0);
                for r in rooms.iter_mut().filter(mine) {
                    r.0 -= room;
                }
                (room > 0.0).then_some((slope, room))
            })
            .collect();
        Slopes { pieces }
    }

    /// The least sum at `rest`, asked for `rest` never falling (one pass over the pieces);
    /// infinite when the caps cannot hold it.
    pub(super) fn sweep(&self) -> impl FnMut(f64) -> f64 + '_ {
        let (mut j, mut filled, mut sum) = (0usize, 0.0f64, 0.0f64);
        move |rest| {
            while j < self.pieces.len() && filled + self.pieces[j].1 <= rest {
                filled += self.pieces[j].1;
                sum += self.pieces[j].0 * self.pieces[j].1;
                j += 1;
            }
            match self.pieces.get(j) {
                _ if filled >= rest => sum,
                Some(&(slope, _)) => sum + slope * (rest - filled),
                None => f64::INFINITY,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The water level is the least Σ φ(m_g) over every whole split of the rest, for a convex
    /// φ and caps small and large.
    #[test]
    fn the_water_level_is_the_least_split() {
        let f: Vec<f64> = (0..40).map(|i| (i as f64).powf(1.7) + 0.5 * i as f64).collect();
        let phi = Minorant::of(&f, 1.0);
        for caps in [vec![3.0, 7.0, f64::INFINITY], vec![1.0, 1.0, 2.0, f64::INFINITY], vec![5.0, f64::INFINITY]] {
            for rest in 0..30usize {
                let mut best = f64::INFINITY;
                let finite: Vec<usize> = caps.iter().filter(|c| c.is_finite()).map(|&c| c as usize).collect();
                // Every whole split of the finite regions; the base takes what is left.
                let mut split = vec![0usize; finite.len()];
                loop {
                    let used: usize = split.iter().sum();
                    if used <= rest {
                        let v: f64 =
                            split.iter().map(|&x| phi.at(x as f64)).sum::<f64>() + phi.at((rest - used) as f64);
                        best = best.min(v);
                    }
                    let mut k = 0;
                    while k < split.len() && split[k] == finite[k] {
                        split[k] = 0;
                        k += 1;
                    }
                    if k == split.len() {
                        break;
                    }
                    split[k] += 1;
                }
                let w = water(&phi, &caps, rest as f64);
                assert!(w <= best + 1e-9, "caps {caps:?} rest {rest}: water {w} above a split's {best}");
                assert!(w >= best - 2.0 * f[29], "caps {caps:?} rest {rest}: water {w} far below {best}");
            }
        }
    }

    /// Under nested rooms the cheapest slopes are the least split: three convex functions
    /// (their breakpoints and caps whole, so a whole split is as cheap as any), rooms {0, 1}
    /// and {2} within {0, 1, 2}, and a fourth function outside them uncapped (the base), against every
    /// whole split; and with the rooms wide open, the split with no rooms.
    #[test]
    fn the_cheapest_slopes_under_nested_rooms_are_the_least_split() {
        let curve = |a: f64, b: f64| -> Vec<f64> { (0..40).map(|i| a * (i as f64).powf(b) + i as f64).collect() };
        let phis = [curve(1.0, 1.5), curve(0.3, 2.0), curve(2.0, 1.2), curve(0.5, 1.8)].map(|f| Minorant::of(&f, 1.0));
        let inner = [true, true, false, false];
        let outer = [true, true, true, false];
        let second = [false, false, true, false];
        // Rooms (inner, second, outer): {0, 1} and {2} side by side within {0, 1, 2}.
        for (caps, rooms) in [
            ([6.0, 9.0, 5.0, f64::INFINITY], (7.0, 4.0, 12.0)),
            ([3.0, 20.0, 20.0, f64::INFINITY], (15.0, 3.0, 16.0)),
            ([8.0, 8.0, 8.0, f64::INFINITY], (9.0, 1e9, 30.0)),
        ] {
            let slopes = Slopes::of(
                phis.iter().zip(&caps),
                vec![(rooms.0, &inner[..]), (rooms.1, &second[..]), (rooms.2, &outer[..])],
            );
            let mut least = slopes.sweep();
            for rest in 0..36usize {
                let mut best = f64::INFINITY;
                for a in 0..=caps[0] as usize {
                    for b in 0..=caps[1] as usize {
                        for c in 0..=caps[2] as usize {
                            let (inside, all) = ((a + b) as f64, (a + b + c) as f64);
                            if inside > rooms.0 || c as f64 > rooms.1 || all > rooms.2 || a + b + c > rest {
                                continue;
                            }
                            let d = rest - a - b - c;
                            let v: f64 = [a, b, c, d].iter().zip(&phis).map(|(&m, phi)| phi.at(m as f64)).sum();
                            best = best.min(v);
                        }
                    }
                }
                let got = least(rest as f64);
                assert!((got - best).abs() < 1e-9, "caps {caps:?} rooms {rooms:?} rest {rest}: {got} against {best}");
            }
            let open = Slopes::of(phis.iter().zip(&caps), vec![(1e9, &outer[..])]);
            let none = Slopes::of(phis.iter().zip(&caps), Vec::new());
            let (mut a, mut b) = (open.sweep(), none.sweep());
            for rest in 0..36 {
                assert_eq!(a(rest as f64), b(rest as f64));
            }
        }
    }
}
