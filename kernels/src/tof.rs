//! From VL53L5CX frames to planar beams: which of the 8x8 zones of the front and rear sensors
//! become beams of the observation model.
//!
//! A VL53L5CX in 8x8 mode reports, per zone, a distance in millimetres and a target status; the
//! square field of view is 45 degrees, so each zone spans 45/8 = 5.625 degrees. Zone index =
//! row * 8 + column. Here column 0 is taken as the leftmost zone seen from behind the sensor
//! (looking where it looks), so its azimuth is +3.5 zones (to the left, counter-clockwise), and
//! row 0 the top, elevation +3.5 zones; a sensor mounted the other way round sets
//! [`SensorMount::mirrored`]. The range is taken along the zone's central ray and projected onto
//! the flight plane by cos(elevation) (0.9988 for the two middle rows).
//!
//! Default selection (DESIGN.md): one middle row (row 3) of each sensor, 8 beams per sensor,
//! 16 in total; [`ZoneSelection::middle`] gives the other counts (the paper's Table I is compared
//! at 16 and 32 beams in total, i.e. 8 and 16 per sensor). A zone is a beam only if its status is
//! in the valid set (default: 5 "range valid" and 9 "range valid, large pulse") and its range is
//! within [min_range, max_range]. Beams are listed front sensor first, then rear, row by row,
//! column by column.

use crate::math::{sincos, PI};
use crate::observation::Beam;

/// Zones per side of the 8x8 frame.
pub const SIDE: usize = 8;
/// Zones per frame.
pub const ZONES: usize = SIDE * SIDE;
/// Angular size of one zone, radians (45 degrees / 8).
pub const ZONE_PITCH: f32 = 45.0 / 8.0 * (PI / 180.0);

/// One 8x8 VL53L5CX measurement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TofFrame {
    /// Distance per zone, millimetres.
    pub distance_mm: [i16; ZONES],
    /// Target status per zone (ST's codes; 5 and 9 are valid ranges).
    pub status: [u8; ZONES],
}

impl Default for TofFrame {
    fn default() -> Self {
        TofFrame {
            distance_mm: [0; ZONES],
            status: [0; ZONES],
        }
    }
}

/// Where a sensor sits on the drone (drone frame: x forward, y left, yaw counter-clockwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorMount {
    /// Forward offset from the drone centre, metres.
    pub x: f32,
    /// Leftward offset, metres.
    pub y: f32,
    /// Direction the sensor looks, radians (0 = forward, pi = backward).
    pub yaw: f32,
    /// True if column 0 is the rightmost zone instead of the leftmost.
    pub mirrored: bool,
}

/// Which zones of a frame become beams: rows [first_row, first_row + rows) and, in each,
/// columns first_column, first_column + column_step, ... below 8.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ZoneSelection {
    /// First row used.
    pub first_row: u8,
    /// Number of rows used.
    pub rows: u8,
    /// First column used.
    pub first_column: u8,
    /// Step between used columns (1 = all).
    pub column_step: u8,
}

impl ZoneSelection {
    /// The middle rows giving `beams_per_sensor` beams: 8 (row 3), 16 (rows 3-4), 24, 32
    /// (rows 2-5), ..., 64 (all), or 4 (row 3, every other column). None for other counts.
    pub fn middle(beams_per_sensor: usize) -> Option<Self> {
        match beams_per_sensor {
            4 => Some(ZoneSelection {
                first_row: 3,
                rows: 1,
                first_column: 0,
                column_step: 2,
            }),
            8 | 16 | 24 | 32 | 40 | 48 | 56 | 64 => {
                let rows = (beams_per_sensor / SIDE) as u8;
                Some(ZoneSelection {
                    first_row: (SIDE as u8 - rows) / 2,
                    rows,
                    first_column: 0,
                    column_step: 1,
                })
            }
            _ => None,
        }
    }

    /// Beams per sensor when every selected zone is valid.
    pub fn beams(&self) -> usize {
        let cols = (SIDE.saturating_sub(self.first_column as usize))
            .div_ceil(self.column_step.max(1) as usize);
        self.rows as usize * cols
    }
}

impl Default for ZoneSelection {
    /// One middle row: 8 beams per sensor.
    fn default() -> Self {
        ZoneSelection::middle(8).unwrap()
    }
}

/// Sensors, zone selection and validity rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TofConfig {
    /// The forward-looking sensor.
    pub front: SensorMount,
    /// The backward-looking sensor.
    pub rear: SensorMount,
    /// Zones used from each sensor.
    pub zones: ZoneSelection,
    /// Shortest range accepted, metres.
    pub min_range: f32,
    /// Longest range accepted, metres (the VL53L5CX's specified maximum is 4 m).
    pub max_range: f32,
    /// Bit s set = status code s is a valid range.
    pub valid_status: u32,
}

impl Default for TofConfig {
    /// Both sensors at the drone centre (the paper gives no deck geometry: measure yours),
    /// front looking forward and rear backward, 8 middle-row beams each, ranges 0.02..=4 m,
    /// status 5 or 9.
    fn default() -> Self {
        TofConfig {
            front: SensorMount {
                x: 0.0,
                y: 0.0,
                yaw: 0.0,
                mirrored: false,
            },
            rear: SensorMount {
                x: 0.0,
                y: 0.0,
                yaw: PI,
                mirrored: false,
            },
            zones: ZoneSelection::default(),
            min_range: 0.02,
            max_range: 4.0,
            valid_status: (1 << 5) | (1 << 9),
        }
    }
}

/// Beams of one frame from one sensor, appended to `out` from index `start`; returns the new end.
/// Stops early when `out` is full.
pub fn frame_beams(
    frame: &TofFrame,
    mount: &SensorMount,
    cfg: &TofConfig,
    out: &mut [Beam],
    start: usize,
) -> usize {
    let z = &cfg.zones;
    let mut n = start;
    let step = z.column_step.max(1) as usize;
    let last_row = (z.first_row as usize + z.rows as usize).min(SIDE);
    for row in z.first_row as usize..last_row {
        let elevation = (3.5 - row as f32) * ZONE_PITCH;
        let (_, cos_el) = sincos(elevation);
        for col in (z.first_column as usize..SIDE).step_by(step) {
            let k = row * SIDE + col;
            let status = frame.status[k] as u32;
            let range = frame.distance_mm[k] as f32 * 0.001;
            let valid = status < 32
                && cfg.valid_status & (1 << status) != 0
                && range >= cfg.min_range
                && range <= cfg.max_range;
            if !valid {
                continue;
            }
            if n >= out.len() {
                return n;
            }
            let side = if mount.mirrored { -1.0 } else { 1.0 };
            let azimuth = side * (3.5 - col as f32) * ZONE_PITCH;
            out[n] = Beam::from_polar(mount.x, mount.y, mount.yaw + azimuth, range * cos_el);
            n += 1;
        }
    }
    n
}

/// Beams of the front and (optionally) rear frames into `out`; returns how many were written.
pub fn tof_beams(
    front: Option<&TofFrame>,
    rear: Option<&TofFrame>,
    cfg: &TofConfig,
    out: &mut [Beam],
) -> usize {
    let mut n = 0;
    if let Some(f) = front {
        n = frame_beams(f, &cfg.front, cfg, out, n);
    }
    if let Some(r) = rear {
        n = frame_beams(r, &cfg.rear, cfg, out, n);
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(mm: i16, status: u8) -> TofFrame {
        TofFrame {
            distance_mm: [mm; ZONES],
            status: [status; ZONES],
        }
    }

    #[test]
    fn selections_give_the_documented_counts() {
        for (b, rows) in [(8usize, 3..4), (16, 3..5), (32, 2..6), (64, 0..8)] {
            let z = ZoneSelection::middle(b).unwrap();
            assert_eq!(z.beams(), b);
            assert_eq!(z.first_row as usize..(z.first_row + z.rows) as usize, rows);
        }
        assert_eq!(ZoneSelection::middle(4).unwrap().beams(), 4);
        assert_eq!(ZoneSelection::middle(12), None);
    }

    #[test]
    fn middle_row_beams_fan_out_symmetrically_front_and_back() {
        let cfg = TofConfig::default();
        let f = frame(1000, 5);
        let mut out = [Beam::default(); 32];
        let n = tof_beams(Some(&f), Some(&f), &cfg, &mut out);
        assert_eq!(n, 16);
        // Front: column 0 looks left (+y), column 7 right; mirror images of each other.
        let (l, r) = (out[0], out[7]);
        assert!(l.y > 0.0 && r.y < 0.0 && (l.y + r.y).abs() < 1e-6 && (l.x - r.x).abs() < 1e-6);
        let az = l.y.atan2(l.x);
        assert!((az - 3.5 * ZONE_PITCH).abs() < 1e-6, "{az}");
        // Planar range: 1 m times cos(2.8125 degrees).
        let planar = (l.x * l.x + l.y * l.y).sqrt();
        assert!((planar - (0.5 * ZONE_PITCH).cos()).abs() < 1e-6);
        // Rear beams point backwards.
        assert!(out[8..16].iter().all(|b| b.x < -0.9));
    }

    #[test]
    fn invalid_zones_and_out_of_range_distances_are_skipped() {
        let cfg = TofConfig::default();
        let mut f = frame(1500, 5);
        f.status[3 * SIDE + 2] = 255; // interference flag
        f.status[3 * SIDE + 3] = 9; // valid, large pulse
        f.distance_mm[3 * SIDE + 4] = 4500; // beyond 4 m
        f.distance_mm[3 * SIDE + 5] = 0;
        f.status[2 * SIDE] = 0; // outside the selection: irrelevant
        let mut out = [Beam::default(); 16];
        assert_eq!(tof_beams(Some(&f), None, &cfg, &mut out), 5);
        assert_eq!(tof_beams(None, None, &cfg, &mut out), 0);
        // A short output buffer truncates.
        let mut small = [Beam::default(); 3];
        assert_eq!(tof_beams(Some(&frame(800, 5)), None, &cfg, &mut small), 3);
    }

    #[test]
    fn mounting_offset_and_mirroring_apply() {
        let cfg = TofConfig {
            front: SensorMount {
                x: 0.03,
                y: 0.01,
                yaw: 0.0,
                mirrored: true,
            },
            ..TofConfig::default()
        };
        let mut out = [Beam::default(); 8];
        tof_beams(Some(&frame(500, 5)), None, &cfg, &mut out);
        assert!(out[0].y < 0.01 && out[7].y > 0.01);
        assert!(((out[0].y - 0.01) + (out[7].y - 0.01)).abs() < 1e-6);
        assert!(out[3].x > 0.5 && out[3].x < 0.531);
    }
}
