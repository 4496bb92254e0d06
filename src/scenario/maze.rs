//! The simulated world: a drone maze like the paper's (Fig. 4: a 4 m x 4 m arena, 16 m^2, with
//! walls and box obstacles) plus three artificial mazes of 2.25 m x 2.25 m (5.06 m^2 each), for
//! 31.2 m^2 of structured area in all, as in the paper's extended map. The artificial mazes
//! have the same kind of structure as the real one (walls from the sides, boxes near corners,
//! at other distances), so that a global localization is ambiguous until the drone has seen
//! enough of its surroundings. (Exact copies of rooms of the real maze make the filter, which
//! has no recovery step, lock into the copy in most runs; a real maze with walls placed like a
//! pinwheel is ambiguous up to rotations: both were tried and rejected.)
//!
//! Everything outside the four mazes is [`UNKNOWN`] (no particle starts there, and the distance
//! map gives it r_max: a beam ending there is explained by no obstacle, `kernels::edt`); inside, cells
//! are [`FREE`] except the walls and boxes, rasterized at 0.05 m per cell (a cell is occupied if
//! its centre lies in a wall rectangle). Walls are 0.1 m thick. Flights stay in the real maze
//! ([`FLIGHT_AREA`]), like the paper's, which were flown inside the Vicon volume.

use super::map_io::Map;
use kernels::map::{FREE, OCCUPIED, UNKNOWN};

/// Map resolution, metres per cell (the paper's).
pub const RESOLUTION: f32 = 0.05;
/// Wall thickness, metres.
pub const WALL: f32 = 0.1;
/// The real maze's outline (x0, y0, x1, y1), metres: where the flights happen.
pub const FLIGHT_AREA: (f32, f32, f32, f32) = (0.5, 0.5, 4.5, 4.5);

/// A maze: its outline and its interior obstacles, all rectangles (x0, y0, x1, y1) in metres
/// relative to the outline's lower-left corner.
struct Maze {
    at: (f32, f32),
    size: (f32, f32),
    obstacles: &'static [(f32, f32, f32, f32)],
}

/// The real maze: four walls of different lengths from the four sides (no rotational
/// symmetry), three boxes and a pillar.
const REAL: &[(f32, f32, f32, f32)] = &[
    (1.3, 0.0, 1.4, 1.6), // wall up from the south side
    (2.6, 1.1, 4.0, 1.2), // wall in from the east side
    (0.0, 2.9, 0.9, 3.0), // wall in from the west side
    (2.3, 2.9, 2.4, 4.0), // wall down from the north side
    (2.9, 2.2, 3.5, 2.6), // box 0.6 x 0.4
    (0.5, 1.9, 0.9, 2.3), // box 0.4 x 0.4
    (3.3, 0.3, 3.6, 0.6), // box 0.3 x 0.3 near the south-east corner
    (1.8, 2.3, 2.0, 2.5), // pillar 0.2 x 0.2
];
/// Artificial maze A: a wall up from the south and a box, like the real south-west room but
/// with other distances.
const ART_A: &[(f32, f32, f32, f32)] = &[
    (1.0, 0.0, 1.1, 1.1),
    (0.35, 1.5, 0.75, 1.9),
    (1.5, 1.6, 2.25, 1.7),
];
/// Artificial maze B: a wall down from the north and a box.
const ART_B: &[(f32, f32, f32, f32)] = &[(0.7, 1.3, 0.8, 2.25), (1.35, 0.4, 1.85, 0.7)];
/// Artificial maze C: a wall in from the east, a small box and a wall from the west.
const ART_C: &[(f32, f32, f32, f32)] = &[
    (1.15, 0.9, 2.25, 1.0),
    (1.6, 0.25, 1.9, 0.55),
    (0.0, 1.6, 0.5, 1.7),
];

const MAZES: [Maze; 4] = [
    Maze {
        at: (0.5, 0.5),
        size: (4.0, 4.0),
        obstacles: REAL,
    },
    Maze {
        at: (5.0, 0.5),
        size: (2.25, 2.25),
        obstacles: ART_A,
    },
    Maze {
        at: (5.0, 3.0),
        size: (2.25, 2.25),
        obstacles: ART_B,
    },
    Maze {
        at: (7.75, 0.5),
        size: (2.25, 2.25),
        obstacles: ART_C,
    },
];

/// Total structured area of the mazes (outlines), m^2.
pub fn structured_area() -> f32 {
    MAZES.iter().map(|m| m.size.0 * m.size.1).sum()
}

/// Mark every cell whose centre lies in [x0, x1) x [y0, y1) with `v`.
fn fill(map: &mut Map, r: (f32, f32, f32, f32), v: u8) {
    let g = map.geometry;
    for j in 0..g.height {
        for i in 0..g.width {
            let (cx, cy) = g.cell_centre(i, j);
            if cx >= r.0 && cx < r.2 && cy >= r.1 && cy < r.3 {
                map.set(i, j, v);
            }
        }
    }
}

/// The world map: 10.5 m x 5.75 m at 0.05 m, origin (0, 0), with the four mazes.
pub fn world() -> Map {
    build(4)
}

/// The same map with the real maze only (16 m^2, the artificial mazes left unknown).
pub fn real_only() -> Map {
    build(1)
}

fn build(mazes: usize) -> Map {
    let mut map = Map::filled(210, 115, RESOLUTION, (0.0, 0.0), UNKNOWN);
    for m in MAZES.iter().take(mazes) {
        let (x0, y0) = m.at;
        let (x1, y1) = (x0 + m.size.0, y0 + m.size.1);
        // Outline walls straddle the outline by half a thickness each side.
        let h = WALL / 2.0;
        fill(&mut map, (x0 - h, y0 - h, x1 + h, y1 + h), OCCUPIED);
        fill(&mut map, (x0 + h, y0 + h, x1 - h, y1 - h), FREE);
        for o in m.obstacles {
            fill(&mut map, (x0 + o.0, y0 + o.1, x0 + o.2, y0 + o.3), OCCUPIED);
        }
    }
    map
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_world_has_the_papers_structured_area() {
        assert!((structured_area() - 31.19).abs() < 0.05);
        let m = world();
        // Free area: the outlines minus walls and boxes.
        let free = m.free_area();
        assert!(free > 24.0 && free < 31.2, "{free}");
        assert_eq!(m.at(1.0, 1.0), Some(FREE));
        assert_eq!(m.at(0.5, 1.0), Some(OCCUPIED));
        assert_eq!(m.at(4.75, 1.0), Some(UNKNOWN));
    }
}
