//! Ray casting on the occupancy grid: the exact grid traversal of Amanatides and Woo (1987),
//! which visits every cell a ray passes through, so a ray cannot slip through a one-cell wall
//! diagonally. A ray stops at the boundary of the first [`OCCUPIED`] cell; unknown cells and the
//! outside of the grid return nothing (no target within range).

use super::map_io::Map;
use kernels::map::OCCUPIED;

/// Distance from (x, y) along `angle` (radians, world frame) to the first occupied cell, if it is
/// within `max_range` metres.
pub fn cast(map: &Map, x: f32, y: f32, angle: f32, max_range: f32) -> Option<f32> {
    let g = map.geometry;
    let inv = 1.0 / g.resolution as f64;
    let gx = (x as f64 - g.origin_x as f64) * inv;
    let gy = (y as f64 - g.origin_y as f64) * inv;
    let (dx, dy) = ((angle as f64).cos(), (angle as f64).sin());
    let (w, h) = (g.width as i64, g.height as i64);
    let mut i = gx.floor() as i64;
    let mut j = gy.floor() as i64;
    let step_i = if dx > 0.0 { 1 } else { -1 };
    let step_j = if dy > 0.0 { 1 } else { -1 };
    // Ray parameter (cells) to the next vertical / horizontal cell boundary, and per cell.
    let next = |p: f64, d: f64, c: i64| -> f64 {
        if d > 0.0 {
            ((c + 1) as f64 - p) / d
        } else if d < 0.0 {
            (c as f64 - p) / d
        } else {
            f64::INFINITY
        }
    };
    let mut t_i = next(gx, dx, i);
    let mut t_j = next(gy, dy, j);
    let dt_i = if dx != 0.0 {
        1.0 / dx.abs()
    } else {
        f64::INFINITY
    };
    let dt_j = if dy != 0.0 {
        1.0 / dy.abs()
    } else {
        f64::INFINITY
    };
    let max_t = max_range as f64 * inv;
    let mut t = 0.0;
    loop {
        if i < 0 || j < 0 || i >= w || j >= h {
            return None;
        }
        if map.get(i as u32, j as u32) == OCCUPIED {
            return Some((t / inv) as f32);
        }
        if t_i < t_j {
            t = t_i;
            t_i += dt_i;
            i += step_i;
        } else {
            t = t_j;
            t_j += dt_j;
            j += step_j;
        }
        if t > max_t {
            return None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kernels::map::FREE;

    #[test]
    fn rays_stop_at_the_first_wall_face() {
        let mut m = Map::filled(40, 40, 0.05, (0.0, 0.0), FREE);
        for j in 0..40 {
            m.set(30, j, OCCUPIED); // wall face at x = 1.5
        }
        let d = cast(&m, 0.5, 1.0, 0.0, 4.0).unwrap();
        assert!((d - 1.0).abs() < 1e-4, "{d}");
        let d = cast(&m, 0.5, 1.0, 0.5, 4.0).unwrap();
        assert!((d - 1.0 / 0.5f32.cos()).abs() < 1e-3, "{d}");
        assert_eq!(cast(&m, 0.5, 1.0, std::f32::consts::PI, 4.0), None);
        assert_eq!(cast(&m, 0.5, 1.0, 0.0, 0.9), None);
    }
}
