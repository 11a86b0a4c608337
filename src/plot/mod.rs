//! PNG figures: per-touch search states (the paper's Figs. 3 and 6) and convergence curves
//! (Figs. 8–13), drawn with `plotters`' bitmap backend and an embedded DejaVu Sans font, so
//! that nothing depends on system fonts.

pub mod bag;
pub mod convergence;
pub mod steps;

pub use convergence::{convergence_curve, plot_bench_json};
pub use steps::{record_trial, render_step, Step, StepPanel};

/// Image size of every figure (px).
pub const SIZE: (u32, u32) = (800, 400);

/// Registers the embedded font as plotters' "sans-serif" (once).
pub(crate) fn font() -> &'static str {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TTF shipped in the `dejavu` crate; failure would be a build bug.
        let _ =
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, dejavu::sans::regular());
    });
    "sans-serif"
}

/// A plotters error as anyhow's.
pub(crate) fn draw_err<E: std::error::Error + Send + Sync + 'static>(
    e: plotters::drawing::DrawingAreaErrorKind<E>,
) -> anyhow::Error {
    anyhow::anyhow!("drawing: {e}")
}
