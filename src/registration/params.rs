//! Strategy names and the tuning every strategy takes, validated once.

use super::informed::InformedParams;
use std::fmt;
use std::str::FromStr;

/// The probe-choice strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrategyKind {
    /// Algorithm 1 as listed (Alg. 2 first when the base height is unknown).
    Paper,
    /// Our one-step expected-cost lookahead (the default).
    Informed,
    /// Eqs. 9–10 with σ_d and N_d.
    Probabilistic,
    /// The paper's baseline: random points of a 0.2 mm grid, none twice.
    Random,
    /// Eq. 11, sliding in contact.
    Spiral,
    /// The spiral with registration updates (Eq. 12) and a jump by Eq. 2 (Sec. 4.3).
    Combined,
    /// `informed`'s probe choice over hypotheses of a systematic displacement scale (σ_d,
    /// N_d) and one touch that does not fit, taking over once the exact ones are ruled out
    /// ([`super::robust`]).
    Robust,
}

impl StrategyKind {
    pub const ALL: [StrategyKind; 7] = [
        StrategyKind::Random,
        StrategyKind::Paper,
        StrategyKind::Probabilistic,
        StrategyKind::Informed,
        StrategyKind::Spiral,
        StrategyKind::Combined,
        StrategyKind::Robust,
    ];

    /// Every strategy's name, in the order of [`StrategyKind::ALL`].
    pub const NAMES: [&'static str; 7] =
        ["random", "paper", "probabilistic", "informed", "spiral", "combined", "robust"];

    pub fn as_str(self) -> &'static str {
        match self {
            StrategyKind::Paper => "paper",
            StrategyKind::Informed => "informed",
            StrategyKind::Probabilistic => "probabilistic",
            StrategyKind::Random => "random",
            StrategyKind::Spiral => "spiral",
            StrategyKind::Combined => "combined",
            StrategyKind::Robust => "robust",
        }
    }

    /// Whether the strategy slides in contact (spiral, combined) rather than touching.
    pub fn slides(self) -> bool {
        matches!(self, StrategyKind::Spiral | StrategyKind::Combined)
    }
}

impl fmt::Display for StrategyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for StrategyKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        StrategyKind::ALL.into_iter().find(|k| k.as_str() == s).ok_or_else(|| {
            let names: Vec<_> = StrategyKind::ALL.iter().map(|k| k.as_str()).collect();
            format!("unknown strategy `{s}`; one of: {}", names.join(", "))
        })
    }
}

/// GetPoint when the centroid of S_s is not in S_s.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PaperPoint {
    /// The point of S_s closest to the centroid (Algorithm 1's listing).
    Closest,
    /// A random point of S_s (the text of Sec. 3.1).
    Random,
}

/// Probe choice while the base height is still unknown (Alg. 2), for `paper`, `probabilistic`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeightProbes {
    /// `d = rand(2, 1)`: uniform offsets within half the map extent of the first touch.
    Random,
    /// The `informed` lookahead over the per-region hypotheses.
    Informed,
}

/// The spiral of Eq. 11 and the update spacing of Eq. 12.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpiralParams {
    /// Radial increment per step δr (m).
    pub delta_r_m: f64,
    /// Turns per step γ.
    pub gamma: f64,
    /// Registration update spacing δ_min (m).
    pub delta_min_m: f64,
    /// Give up beyond this radius (m).
    pub max_radius_m: f64,
    /// On the arm: give up once this much path was slid in contact (m).
    pub max_path_m: f64,
}

impl Default for SpiralParams {
    fn default() -> Self {
        // Pitch δr/γ = 3 mm, under the 4 mm goal diameter of the connector map.
        SpiralParams { delta_r_m: 0.00003, gamma: 0.01, delta_min_m: 0.0005, max_radius_m: 0.03, max_path_m: 1.0 }
    }
}

/// Everything a search is tuned by.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchParams {
    pub strategy: StrategyKind,
    /// Touches (descents) before NOT_FOUND.
    pub max_touches: u32,
    /// Relative spread of the displacement length (fraction of ‖d‖).
    pub sigma_d: f64,
    /// Displacement lengths sampled.
    pub n_d: u32,
    pub paper_point: PaperPoint,
    pub height_probes: HeightProbes,
    pub informed: InformedParams,
    pub spiral: SpiralParams,
    /// Grid of the random baseline (m).
    pub random_grid_m: f64,
    /// Once a touch finds the goal region, keep touching until the goal point is located to
    /// this (m), in the deterministic modes ([`super::centring`]); 0 = stop at that touch.
    pub hole_tolerance_m: f64,
    /// Once a touch finds the goal region of a search over yaw, keep touching until the yaw
    /// is known to ± this (rad; [`super::yaw::refine`]); 0 = stop at that touch.
    pub yaw_tolerance_rad: f64,
    /// `probabilistic`: the belief's cells are no finer than this (m; a power of two of the
    /// map's cells, the map's own when it is coarser), [`super::Belief`].
    pub belief_resolution_m: f64,
    /// `probabilistic`: most cells the belief holds before its grid coarsens.
    pub belief_max_cells: usize,
}

/// The belief's default budget (cells): 4 M, 16 MB of f32. An update costs N_d
/// multiply-adds a cell and is bound by memory (a 4 M-cell update is about 12 ms on the 2
/// cores of the CI machine), so this keeps a decision within 20 ms. The widest beliefs of
/// the bundled maps' bench (8 M cells, audio_socket with the displacement 20 % off) then
/// hold 0.2 mm cells while they are that wide.
pub const BELIEF_MAX_CELLS: usize = 1 << 22;

impl Default for SearchParams {
    fn default() -> Self {
        SearchParams {
            strategy: StrategyKind::Informed,
            max_touches: 60,
            sigma_d: 0.2,
            n_d: 20,
            paper_point: PaperPoint::Closest,
            height_probes: HeightProbes::Random,
            informed: InformedParams::default(),
            spiral: SpiralParams::default(),
            random_grid_m: 0.0002,
            hole_tolerance_m: 0.0,
            yaw_tolerance_rad: 0.0,
            belief_resolution_m: 1e-4,
            belief_max_cells: BELIEF_MAX_CELLS,
        }
    }
}

pub use crate::tuning::ParamError;

/// The operator-tunable fields: ROS name, unit and range, owned here once.
pub mod tunable {
    use super::StrategyKind;
    use crate::tuning::{Range, Tunable};
    pub const STRATEGY: Tunable = Tunable::new("strategy", "", Range::OneOf(&StrategyKind::NAMES));
    pub const MAX_TOUCHES: Tunable = Tunable::new("max_touches", "", Range::Count { min: 1, max: 100_000 });
    pub const SIGMA_D: Tunable = Tunable::new("sigma_d", "of ‖d‖", Range::real(0.0, false, 1.0, false));
    pub const N_D: Tunable = Tunable::new("n_d", "", Range::Count { min: 1, max: 200 });
    pub const DELTA_R: Tunable = Tunable::new("delta_r", "m", Range::real(0.0, true, 0.001, false));
    pub const GAMMA: Tunable = Tunable::new("gamma", "turns per step", Range::real(0.0, true, 0.5, true));
    pub const DELTA_MIN: Tunable = Tunable::new("delta_min", "m", Range::real(0.0, true, 0.01, false));
    pub const MAX_RADIUS: Tunable = Tunable::new("max_radius", "m", Range::real(0.0, true, 1.0, false));
    pub const MAX_SLIDE_PATH: Tunable = Tunable::new("max_slide_path", "m", Range::real(0.0, true, 100.0, false));
    pub const RANDOM_GRID: Tunable = Tunable::new("random_grid", "m", Range::real(0.0, true, 0.01, false));
    pub const HOLE_TOLERANCE: Tunable = Tunable::new("hole_tolerance", "m", Range::real(0.0, false, 0.01, false));
    pub const YAW_TOLERANCE: Tunable = Tunable::new("yaw_tolerance", "rad", Range::real(0.0, false, 0.5, false));
}

impl SearchParams {
    /// The probabilistic belief's grid on a map of `map_resolution_m`.
    pub fn belief_grid(&self, map_resolution_m: f64) -> super::BeliefGrid {
        super::BeliefGrid::new(map_resolution_m, self.belief_resolution_m, self.belief_max_cells)
    }

    /// `combined`'s probabilistic update along the path.
    pub(super) fn sweep_spread(&self, map: &crate::map::Map, base_height_m: Option<f64>) -> super::sweep::Spread {
        super::sweep::Spread {
            sigma_d: self.sigma_d,
            n_d: self.n_d,
            grid: self.belief_grid(map.resolution_m),
            base_height_m,
        }
    }

    /// Checks every range; the first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        use tunable::*;
        MAX_TOUCHES.count(self.max_touches)?;
        SIGMA_D.real(self.sigma_d)?;
        N_D.count(self.n_d)?;
        let alpha_ok = |a: f64| a.is_finite() && a >= 0.0;
        if self.informed.candidates == 0 || !(alpha_ok(self.informed.alpha) && alpha_ok(self.informed.robust_alpha)) {
            let reason = format!("need candidates ≥ 1 and alpha, robust_alpha ≥ 0, got {:?}", self.informed);
            return Err(ParamError { name: "informed", reason });
        }
        DELTA_R.real(self.spiral.delta_r_m)?;
        GAMMA.real(self.spiral.gamma)?;
        DELTA_MIN.real(self.spiral.delta_min_m)?;
        MAX_RADIUS.real(self.spiral.max_radius_m)?;
        MAX_SLIDE_PATH.real(self.spiral.max_path_m)?;
        RANDOM_GRID.real(self.random_grid_m)?;
        HOLE_TOLERANCE.real(self.hole_tolerance_m)?;
        YAW_TOLERANCE.real(self.yaw_tolerance_rad)?;
        if !(self.belief_resolution_m.is_finite() && self.belief_resolution_m >= 0.0) || self.belief_max_cells < 1024 {
            let reason = format!(
                "need a finite resolution ≥ 0 m and at least 1024 cells, got {} m and {} cells",
                self.belief_resolution_m, self.belief_max_cells
            );
            return Err(ParamError { name: "belief", reason });
        }
        Ok(())
    }
}
