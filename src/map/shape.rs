//! The shapes a map file paints regions with, in map-frame metres.

use serde::Deserialize;

/// One shape of a region (`shape: {circle: {center: [x, y], radius: r}}` and so on).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Circle { center: [f64; 2], radius: f64 },
    Rect { min: [f64; 2], max: [f64; 2] },
    Polygon { points: Vec<[f64; 2]> },
    Ring { center: [f64; 2], inner: f64, outer: f64 },
}

// The YAML form is a map with exactly one of these keys (serde_yaml reads enums only as
// `!tags`, which SPEC.md's format does not use).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShapeForm {
    circle: Option<CircleForm>,
    rect: Option<RectForm>,
    polygon: Option<PolygonForm>,
    ring: Option<RingForm>,
}
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CircleForm {
    center: [f64; 2],
    radius: f64,
}
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RectForm {
    min: [f64; 2],
    max: [f64; 2],
}
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PolygonForm {
    points: Vec<[f64; 2]>,
}
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RingForm {
    center: [f64; 2],
    inner: f64,
    outer: f64,
}

impl<'de> Deserialize<'de> for Shape {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let f = ShapeForm::deserialize(d)?;
        let mut shapes = Vec::new();
        if let Some(c) = f.circle {
            shapes.push(Shape::Circle { center: c.center, radius: c.radius });
        }
        if let Some(r) = f.rect {
            shapes.push(Shape::Rect { min: r.min, max: r.max });
        }
        if let Some(p) = f.polygon {
            shapes.push(Shape::Polygon { points: p.points });
        }
        if let Some(r) = f.ring {
            shapes.push(Shape::Ring { center: r.center, inner: r.inner, outer: r.outer });
        }
        match shapes.len() {
            1 => Ok(shapes.remove(0)),
            0 => Err(serde::de::Error::custom("a shape needs one of `circle`, `rect`, `polygon`, `ring`")),
            _ => Err(serde::de::Error::custom("a shape has exactly one of `circle`, `rect`, `polygon`, `ring`")),
        }
    }
}

impl Shape {
    /// Whether the point `(x, y)` (metres) is covered. Cells are painted by their centres.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        match self {
            Shape::Circle { center, radius } => dist2(center, x, y) <= radius * radius,
            Shape::Rect { min, max } => x >= min[0] && x <= max[0] && y >= min[1] && y <= max[1],
            Shape::Ring { center, inner, outer } => {
                let d2 = dist2(center, x, y);
                d2 >= inner * inner && d2 <= outer * outer
            }
            Shape::Polygon { points } => point_in_polygon(points, x, y),
        }
    }

    /// Sets `row[x] = value` for every cell x whose centre `((x + 0.5) · resolution, cy)` the
    /// shape covers: the cells [`Shape::contains`] covers, found for a polygon from its edge
    /// crossings with the row (O(edges + cells) instead of O(edges · cells)).
    pub fn paint_row<T: Copy>(&self, cy: f64, resolution: f64, row: &mut [T], value: T) {
        let Shape::Polygon { points } = self else {
            for (x, cell) in row.iter_mut().enumerate() {
                if self.contains((x as f64 + 0.5) * resolution, cy) {
                    *cell = value;
                }
            }
            return;
        };
        // The even-odd rule of point_in_polygon: (x, cy) is inside when an odd number of the
        // crossings lie strictly right of x. Same expression, same floats, same cells.
        let mut crossings: Vec<f64> = Vec::new();
        let mut j = points.len() - 1;
        for i in 0..points.len() {
            let (pi, pj) = (points[i], points[j]);
            if (pi[1] > cy) != (pj[1] > cy) {
                crossings.push((pj[0] - pi[0]) * (cy - pi[1]) / (pj[1] - pi[1]) + pi[0]);
            }
            j = i;
        }
        crossings.sort_unstable_by(f64::total_cmp);
        let mut right = 0; // crossings[..right] are <= x
        for (x, cell) in row.iter_mut().enumerate() {
            let cx = (x as f64 + 0.5) * resolution;
            while right < crossings.len() && crossings[right] <= cx {
                right += 1;
            }
            if (crossings.len() - right) % 2 == 1 {
                *cell = value;
            }
        }
    }

    /// Why the shape is malformed, if it is: the sub-field and the reason.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        let finite = |v: &[f64]| v.iter().all(|c| c.is_finite());
        match self {
            Shape::Circle { center, radius } => {
                if !finite(center) || !radius.is_finite() || *radius <= 0.0 {
                    return Err(("circle.radius", format!("radius must be a positive finite length, got {radius}")));
                }
            }
            Shape::Rect { min, max } => {
                if !finite(min) || !finite(max) || min[0] >= max[0] || min[1] >= max[1] {
                    return Err(("rect.max", format!("max {max:?} must exceed min {min:?} in x and y")));
                }
            }
            Shape::Ring { center, inner, outer } => {
                if !finite(center) || !inner.is_finite() || !outer.is_finite() || *inner < 0.0 || inner >= outer {
                    return Err(("ring.outer", format!("need 0 <= inner < outer, got inner {inner}, outer {outer}")));
                }
            }
            Shape::Polygon { points } => {
                if points.len() < 3 {
                    return Err(("polygon.points", format!("need at least 3 points, got {}", points.len())));
                }
                if points.len() > MAX_POLYGON_POINTS {
                    return Err((
                        "polygon.points",
                        format!("{} points; at most {MAX_POLYGON_POINTS} (simplify the outline)", points.len()),
                    ));
                }
                if let Some(i) = points.iter().position(|p| !finite(p)) {
                    return Err(("polygon.points", format!("point {i} is not finite (NaN or infinite)")));
                }
            }
        }
        Ok(())
    }
}

/// Most points a polygon may have: an outline from CAD, simplified, has far fewer.
pub const MAX_POLYGON_POINTS: usize = 10_000;

fn dist2(c: &[f64; 2], x: f64, y: f64) -> f64 {
    (x - c[0]).powi(2) + (y - c[1]).powi(2)
}

/// Even-odd rule.
fn point_in_polygon(points: &[[f64; 2]], x: f64, y: f64) -> bool {
    let mut inside = false;
    let mut j = points.len() - 1;
    for i in 0..points.len() {
        let (pi, pj) = (points[i], points[j]);
        if (pi[1] > y) != (pj[1] > y) && x < (pj[0] - pi[0]) * (y - pi[1]) / (pj[1] - pi[1]) + pi[0] {
            inside = !inside;
        }
        j = i;
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The row painter covers exactly the cells `contains` covers: random polygons (self-
    /// intersecting ones and vertices on cell centres among them), circles, rings and rects.
    #[test]
    fn paint_row_covers_the_cells_contains_covers() {
        let mut rng = crate::rng::Rng::new(7);
        let (w, res) = (64usize, 0.001);
        for trial in 0..300 {
            let n = 3 + rng.below(40);
            // Every third polygon has its vertices on cell centres, where a crossing ties.
            let snap = |v: f64| if trial % 3 == 0 { ((v / res).floor() + 0.5) * res } else { v };
            let points: Vec<[f64; 2]> =
                (0..n).map(|_| [snap(rng.range(-0.005, 0.07)), snap(rng.range(-0.005, 0.07))]).collect();
            let shapes = [
                Shape::Polygon { points },
                Shape::Circle {
                    center: [rng.range(0.0, 0.064), rng.range(0.0, 0.064)],
                    radius: rng.range(0.001, 0.03),
                },
                Shape::Ring { center: [0.03, 0.03], inner: rng.range(0.0, 0.01), outer: rng.range(0.011, 0.04) },
                Shape::Rect { min: [0.01, 0.02], max: [rng.range(0.011, 0.07), 0.05] },
            ];
            for shape in &shapes {
                for y in 0..w {
                    let cy = (y as f64 + 0.5) * res;
                    let mut row = vec![false; w];
                    shape.paint_row(cy, res, &mut row, true);
                    for (x, &painted) in row.iter().enumerate() {
                        assert_eq!(
                            painted,
                            shape.contains((x as f64 + 0.5) * res, cy),
                            "trial {trial} {shape:?} at ({x}, {y})"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn shapes_cover_what_they_say() {
        let c = Shape::Circle { center: [1.0, 1.0], radius: 0.5 };
        assert!(c.contains(1.2, 1.2) && !c.contains(1.5, 1.5));
        let r = Shape::Ring { center: [0.0, 0.0], inner: 1.0, outer: 2.0 };
        assert!(r.contains(1.5, 0.0) && !r.contains(0.5, 0.0) && !r.contains(2.5, 0.0));
        let p = Shape::Polygon { points: vec![[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]] };
        assert!(p.contains(0.5, 0.5) && !p.contains(1.5, 1.5));
        let q = Shape::Rect { min: [0.0, 0.0], max: [1.0, 2.0] };
        assert!(q.contains(0.5, 1.9) && !q.contains(1.1, 0.5));
    }

    #[test]
    fn yaml_form_is_a_single_key_map() {
        let s: Shape = serde_yaml::from_str("{circle: {center: [0.02, 0.02], radius: 0.01}}").unwrap();
        assert_eq!(s, Shape::Circle { center: [0.02, 0.02], radius: 0.01 });
        assert!(serde_yaml::from_str::<Shape>("{circle: {center: [0, 0], radius: 1, x: 2}}").is_err());
    }
}
