//! The evaluation family: missions generated from a seed, to judge a path-following
//! strategy beyond the few named paths (docs/smrc.md, "Evaluation"). A family is a list of
//! [`Scenario`]s (a path and a plant), each flown at every bound of [`E_MAX_M`], so that
//! the same scenario at a looser bound can be compared with a tighter one.
//!
//! Scenario i of seed s depends only on (s, i): it draws from its own SplitMix64 stream
//! (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014),
//! seeded with the SplitMix64 mix of s and i; a training family and an evaluation family are
//! disjoint when their seeds differ.

use crate::plant::PlantDraw;

/// The bounds each scenario is flown at, m.
pub const E_MAX_M: [f64; 6] = [0.1, 0.15, 0.2, 0.25, 0.3, 0.4];

/// Random polylines: legs, their lengths (m), the turns (deg, either way) and the corner
/// radius (m, reduced where a short leg between sharp turns cannot hold it).
pub const POLYLINE_LEGS: (u64, u64) = (8, 12);
pub const POLYLINE_LEG_M: (f64, f64) = (1.5, 5.0);
pub const POLYLINE_TURN_DEG: (f64, f64) = (20.0, 150.0);
pub const POLYLINE_RADIUS_M: (f64, f64) = (0.2, 2.0);
/// A corner radius is at most this fraction of what the legs allow, 1.
const RADIUS_FIT: f64 = 0.95;
/// Circles and figure-eights: the circle's radius, m, and the polygon's vertices per lap.
pub const CIRCLE_RADIUS_M: (f64, f64) = (1.5, 4.0);
const CIRCLE_VERTICES: usize = 24;
/// Hairpins (two U-turns, a lawnmower's): the width of a U-turn and the rows' length, m.
pub const HAIRPIN_WIDTH_M: (f64, f64) = (0.5, 1.5);
pub const HAIRPIN_ROW_M: (f64, f64) = (3.0, 6.0);
/// The plant: the sweep's ranges (sweeps/default.toml), the current up to 0.2 m/s.
pub const ADDED_MASS_SCALE: (f64, f64) = (0.7, 1.3);
/// Damping factor: normal, mean 1, standard deviation 0.15, clamped (sweeps/default.toml).
pub const DAMPING_SCALE: (f64, f64, f64, f64) = (1.0, 0.15, 0.6, 1.4);
pub const THRUST_MAX_N: (f64, f64) = (11.77, 14.71);
pub const CURRENT_SPEED_M_S: (f64, f64) = (0.0, 0.2);

/// The family's make-up: how many scenarios of each kind, in this order; the named paths
/// come last, one scenario each.
pub const POLYLINES: u64 = 24;
pub const CIRCLES: u64 = 6;
pub const FIGURE_EIGHTS: u64 = 4;
pub const HAIRPINS: u64 = 6;

/// What kind of path a scenario flies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    Polyline,
    Circle,
    FigureEight,
    Hairpin,
    Named(&'static str),
}

impl Shape {
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Polyline => "polyline",
            Shape::Circle => "circle",
            Shape::FigureEight => "figure-eight",
            Shape::Hairpin => "hairpin",
            Shape::Named(name) => name,
        }
    }
}

/// A path and a plant.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub index: u64,
    pub shape: Shape,
    /// The controller's `path` parameter (inline grammar, or a name).
    pub path: String,
    pub plant: PlantDraw,
}

/// SplitMix64: a 64-bit state advanced by the golden-ratio increment, and its output mix.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

    fn mix(mut z: u64) -> u64 {
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// The stream of scenario `index` of `seed`.
    pub fn stream(seed: u64, index: u64) -> SplitMix64 {
        SplitMix64(Self::mix(seed.wrapping_add(Self::mix(index.wrapping_add(Self::GOLDEN)))))
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(Self::GOLDEN);
        Self::mix(self.0)
    }

    /// Uniform in [0, 1), from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn uniform(&mut self, (low, high): (f64, f64)) -> f64 {
        low + (high - low) * self.unit()
    }

    /// Uniform over the integers low ..= high.
    pub fn integer(&mut self, (low, high): (u64, u64)) -> u64 {
        low + self.next_u64() % (high - low + 1)
    }

    /// +1 or -1, even odds.
    pub fn sign(&mut self) -> f64 {
        if self.next_u64() >> 63 == 0 { 1.0 } else { -1.0 }
    }

    /// Normal (Box-Muller, two uniforms), clamped to [low, high].
    pub fn normal_clamped(&mut self, (mean, std, low, high): (f64, f64, f64, f64)) -> f64 {
        let (u1, u2) = (1.0 - self.unit(), self.unit());
        let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        (mean + std * z).clamp(low, high)
    }
}

/// A plant within the sweep's ranges, the current in a uniform direction.
pub fn draw_plant(rng: &mut SplitMix64) -> PlantDraw {
    let added_mass_scale = rng.uniform(ADDED_MASS_SCALE);
    let damping_scale = rng.normal_clamped(DAMPING_SCALE);
    let thrust_max_n = rng.uniform(THRUST_MAX_N);
    let speed = rng.uniform(CURRENT_SPEED_M_S);
    let (sin, cos) = rng.uniform((0.0, std::f64::consts::TAU)).sin_cos();
    PlantDraw {
        added_mass_scale,
        damping_scale,
        thrust_max_n,
        current_ned_m_s: [speed * cos, speed * sin, 0.0],
    }
}

/// Level waypoints (north, east) and a corner radius in the inline grammar.
fn inline(points: &[[f64; 2]], radius_m: f64) -> String {
    let mut text: Vec<String> = points.iter().map(|[n, e]| format!("{n:.6} {e:.6} 0")).collect();
    text.push(format!("radius={radius_m:.6}"));
    text.join("; ")
}

/// The largest radius every leg can hold: leg j needs r (tan(a_j / 2) + tan(a_{j+1} / 2))
/// for the turns a at its two ends (geometry.rs), m.
fn radius_fit(points: &[[f64; 2]]) -> f64 {
    let direction = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]).atan2(b[1] - a[1]);
    let n = points.len();
    let turn_tan = |i: usize| {
        if i == 0 || i == n - 1 {
            return 0.0;
        }
        let turn = direction(points[i], points[i + 1]) - direction(points[i - 1], points[i]);
        let turn =
            (turn + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        (turn.abs() / 2.0).tan()
    };
    (0..n - 1)
        .map(|j| {
            let (a, b) = (points[j], points[j + 1]);
            let length = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            let needed = turn_tan(j) + turn_tan(j + 1);
            if needed > 0.0 { length / needed } else { f64::INFINITY }
        })
        .fold(f64::INFINITY, f64::min)
}

/// 8-12 legs from the origin heading north, each turn 20-150 degrees either way.
fn polyline(rng: &mut SplitMix64) -> String {
    let legs = rng.integer(POLYLINE_LEGS);
    let (mut heading, mut point) = (0.0f64, [0.0, 0.0]);
    let mut points = vec![point];
    for leg in 0..legs {
        if leg > 0 {
            heading += rng.sign() * rng.uniform(POLYLINE_TURN_DEG).to_radians();
        }
        let length = rng.uniform(POLYLINE_LEG_M);
        point = [point[0] + length * heading.cos(), point[1] + length * heading.sin()];
        points.push(point);
    }
    let radius = rng.uniform(POLYLINE_RADIUS_M).min(RADIUS_FIT * radius_fit(&points));
    inline(&points, radius)
}

/// One lap of a circle of radius R from the origin heading north, turning to `side` (+1
/// east, -1 west): the vertices R (sin phi, side (1 - cos phi)), phi = 2 pi k / n, for k
/// in `from ..= n`.
fn circle_points(radius_m: f64, side: f64, from: usize) -> Vec<[f64; 2]> {
    (from..=CIRCLE_VERTICES)
        .map(|k| {
            let phi = std::f64::consts::TAU * k as f64 / CIRCLE_VERTICES as f64;
            [radius_m * phi.sin(), side * radius_m * (1.0 - phi.cos())]
        })
        .collect()
}

/// The corner radius that makes a regular polygon of circumradius R nearly its circle:
/// the inscribed radius R cos(pi / n), by [`RADIUS_FIT`].
fn circle_corner_radius(radius_m: f64) -> f64 {
    RADIUS_FIT * radius_m * (std::f64::consts::PI / CIRCLE_VERTICES as f64).cos()
}

/// The family's circle of radius R, one lap turning to `side` (+1 east, -1 west), in the
/// path grammar.
pub fn circle_path(radius_m: f64, side: f64) -> String {
    inline(&circle_points(radius_m, side, 0), circle_corner_radius(radius_m))
}

fn circle(rng: &mut SplitMix64) -> String {
    let radius = rng.uniform(CIRCLE_RADIUS_M);
    circle_path(radius, rng.sign())
}

/// A lap of one circle and a lap of its mirror image, through the origin both times (the
/// first lap's last vertex, the origin, left out: the chord through it is straight, and a
/// vertex with no turn would only be rounded to a near-collinear corner).
fn figure_eight(rng: &mut SplitMix64) -> String {
    let radius = rng.uniform(CIRCLE_RADIUS_M);
    let side = rng.sign();
    let mut points = circle_points(radius, side, 0);
    points.pop();
    points.extend(circle_points(radius, -side, 1));
    inline(&points, circle_corner_radius(radius))
}

/// Three rows joined by two U-turns of the drawn width, the corner radius up to the half
/// width the U-turn holds.
fn hairpin(rng: &mut SplitMix64) -> String {
    let width = rng.uniform(HAIRPIN_WIDTH_M);
    let row = rng.uniform(HAIRPIN_ROW_M);
    let side = rng.sign();
    let radius = rng.uniform((0.4, RADIUS_FIT)) * width / 2.0;
    let points = [
        [0.0, 0.0],
        [row, 0.0],
        [row, side * width],
        [0.0, side * width],
        [0.0, 2.0 * side * width],
        [row, 2.0 * side * width],
    ];
    inline(&points, radius)
}

/// The number of scenarios of a family.
pub fn scenario_count() -> u64 {
    POLYLINES + CIRCLES + FIGURE_EIGHTS + HAIRPINS + smrc_control::path::NAMED_PATHS.len() as u64
}

/// Scenario `index` of the family of `seed`.
pub fn scenario(seed: u64, index: u64) -> Scenario {
    let mut rng = SplitMix64::stream(seed, index);
    let plant = draw_plant(&mut rng);
    let bounds = [POLYLINES, CIRCLES, FIGURE_EIGHTS, HAIRPINS];
    let (mut start, mut kind) = (0, 0);
    while kind < bounds.len() && index >= start + bounds[kind] {
        start += bounds[kind];
        kind += 1;
    }
    let (shape, path) = match kind {
        0 => (Shape::Polyline, polyline(&mut rng)),
        1 => (Shape::Circle, circle(&mut rng)),
        2 => (Shape::FigureEight, figure_eight(&mut rng)),
        3 => (Shape::Hairpin, hairpin(&mut rng)),
        _ => {
            let named = &smrc_control::path::NAMED_PATHS[(index - start) as usize];
            (Shape::Named(named.name), named.name.to_string())
        }
    };
    Scenario { index, shape, path, plant }
}

/// Every scenario of the family of `seed`.
pub fn family(seed: u64) -> Vec<Scenario> {
    (0..scenario_count()).map(|i| scenario(seed, i)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use smrc_control::path::load_path;

    #[test]
    fn every_scenario_is_a_valid_path_and_repeats_from_its_seed() {
        let family = family(7);
        assert_eq!(family.len() as u64, scenario_count());
        for scenario in &family {
            let path = load_path(&scenario.path, None)
                .unwrap_or_else(|e| panic!("{}: {e}\n{}", scenario.index, scenario.path));
            assert!(path.length_m() > 5.0, "{}", scenario.path);
            assert_eq!(scenario, &super::scenario(7, scenario.index));
            let p = &scenario.plant;
            assert!((0.7..=1.3).contains(&p.added_mass_scale));
            assert!((11.77..=14.71).contains(&p.thrust_max_n));
            assert!(p.current_ned_m_s[0].hypot(p.current_ned_m_s[1]) <= 0.2 + 1e-12);
        }
        assert_ne!(super::scenario(8, 0), family[0]);
    }

    #[test]
    fn a_circle_is_nearly_its_circumference() {
        // 24 chords of a 2 m circle rounded by 0.95 of the inscribed radius: the length lies
        // between the inscribed circle's and the polygon's perimeter.
        let radius = 2.0;
        let path =
            load_path(&inline(&circle_points(radius, 1.0, 0), circle_corner_radius(radius)), None)
                .unwrap();
        let polygon = 2.0 * 24.0 * radius * (std::f64::consts::PI / 24.0).sin();
        let inscribed = std::f64::consts::TAU * radius * (std::f64::consts::PI / 24.0).cos();
        assert!(path.length_m() < polygon && path.length_m() > 0.99 * inscribed);
    }

    #[test]
    fn uniforms_fill_the_unit_interval() {
        let mut rng = SplitMix64::stream(1, 2);
        let draws: Vec<f64> = (0..10_000).map(|_| rng.unit()).collect();
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        assert!((mean - 0.5).abs() < 0.01, "{mean}");
        assert!(draws.iter().all(|u| (0.0..1.0).contains(u)));
    }
}
