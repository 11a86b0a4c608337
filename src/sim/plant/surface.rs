//! The object's surface as the probe meets it: pressed into from above, met sideways as a
//! wall, and rubbed along with friction.
//!
//! The probe is a point; the object is the map's height field, each cell a column up to its
//! face. A point inside a column is pushed out the shortest way (a penalty contact):
//! - up, by the depth below the face, when that is the shortest way out, or when the depth
//!   is under [`WALL_MIN_DEPTH_M`] (a step that low is climbed, and a probe pressing a flat
//!   face near an edge is not pushed off it);
//! - else sideways, towards the nearest point of the plane whose column ends below the probe
//!   (within [`WALL_SEARCH_M`]): the probe met a wall, or sits in a hole against its side.
//!
//! Friction opposes the motion along the surface: `μ·|F_push|`, smoothed below
//! [`FRICTION_SLIP_MPS`] so that the integrator sees no step at rest.

use crate::map::Map;
use nalgebra::{Vector2, Vector3};

/// Columns less than this above the probe are climbed rather than walls (m).
pub const WALL_MIN_DEPTH_M: f64 = 0.0005;
/// How far sideways a way out of a wall is looked for (m).
pub const WALL_SEARCH_M: f64 = 0.001;
/// Friction reaches its full value at this sliding speed (m/s).
pub const FRICTION_SLIP_MPS: f64 = 0.002;

/// The surface's force on a probe at map point `m` (z above the base plane) moving at
/// `velocity` (map frame): stiffness `k` N/m, damping `c` N·s/m while moving in, friction
/// coefficient `mu`. Map frame.
pub fn force(map: &Map, m: &Vector3<f64>, velocity: &Vector3<f64>, k: f64, c: f64, mu: f64) -> Vector3<f64> {
    let face_m = map.regions[map.region_at(map.cell_of(m.xy()))].height_m;
    let depth_m = face_m - m.z;
    if depth_m <= 0.0 {
        return Vector3::zeros();
    }
    let wall = if depth_m >= WALL_MIN_DEPTH_M { wall_exit(map, m).filter(|(d, _, _)| *d < depth_m) } else { None };
    let push = match wall {
        Some((d, dir, exit_face_m)) => {
            let inward_mps = (-velocity.xy().dot(&dir)).max(0.0);
            let f = k * d + c * inward_mps;
            // The face the probe came from (or is pushed back onto) still holds it up.
            let below_m = (exit_face_m - m.z).max(0.0);
            let up = if below_m > 0.0 { k * below_m + c * (-velocity.z).max(0.0) } else { 0.0 };
            Vector3::new(dir.x * f, dir.y * f, up)
        }
        None => Vector3::z() * (k * depth_m + c * (-velocity.z).max(0.0)),
    };
    // Friction along the surface pressed: the plane under a face, the vertical at a wall.
    let along = if push.xy().norm() == 0.0 {
        Vector3::new(velocity.x, velocity.y, 0.0)
    } else {
        Vector3::new(0.0, 0.0, velocity.z)
    };
    let speed = along.norm();
    if mu <= 0.0 || speed == 0.0 {
        return push;
    }
    push - along * (mu * push.norm() * (speed / FRICTION_SLIP_MPS).tanh() / speed)
}

/// The nearest way out of the column at `m` sideways: the distance to the nearest point of a
/// cell whose face is below the probe (or less than [`WALL_MIN_DEPTH_M`] above it), and the
/// direction to it, and that cell's face, within [`WALL_SEARCH_M`].
fn wall_exit(map: &Map, m: &Vector3<f64>) -> Option<(f64, Vector2<f64>, f64)> {
    let r = map.resolution_m;
    let (cx, cy) = map.cell_of(m.xy());
    let reach = (WALL_SEARCH_M / r).ceil() as i32;
    let mut best: Option<(f64, Vector2<f64>, f64)> = None;
    for dy in -reach..=reach {
        for dx in -reach..=reach {
            let cell = (cx + dx, cy + dy);
            // Columns the probe is at most slightly inside are a way out (it presses on them).
            let face_m = map.regions[map.region_at(cell)].height_m;
            if face_m > m.z + WALL_MIN_DEPTH_M {
                continue;
            }
            // The nearest point of that cell's square.
            let lo = Vector2::new(cell.0 as f64 * r, cell.1 as f64 * r);
            let q = Vector2::new(m.x.clamp(lo.x, lo.x + r), m.y.clamp(lo.y, lo.y + r));
            let v = q - m.xy();
            let d = v.norm();
            if d > 0.0 && d <= WALL_SEARCH_M && best.is_none_or(|(b, _, _)| d < b) {
                best = Some((d, v / d, face_m));
            }
        }
    }
    best
}
