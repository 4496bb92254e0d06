//! Reader for real flight recordings in the layout of the Matrix_ToF_Drones "Flight DataSet"
//! (`state_ToF.csv`, `state_Crazyflie_group00.csv`, `state_Crazyflie_group01.csv`,
//! `state_Vicon.csv`; see `tests/data/flights/README.md`), with the repairs its pitfalls need:
//!
//! - ToF frames whose stamp repeats the next frame's (after a 133 ms gap) are moved back one
//!   15 Hz period;
//! - Vicon time is rebuilt from the row order of each body: a least-squares line of stamp
//!   against row index over the rows before the trailing repeats of the last stamp;
//! - a lag `vicon_lag_ms` is subtracted from the rebuilt Vicon time (fitted by
//!   [`super::fit`], about 80-100 ms);
//! - the state estimate's yaw is converted from degrees to radians.

use anyhow::{anyhow, bail, Context, Result};
use kernels::tof::{TofFrame, ZONES};
use std::path::Path;

/// One ToF frame with its time, milliseconds.
#[derive(Clone, Debug)]
pub struct StampedFrame {
    /// Time, ms (recording clock).
    pub t: f64,
    /// The frame.
    pub frame: TofFrame,
}

/// A time series of samples (t ms, values).
#[derive(Clone, Debug, Default)]
pub struct Series {
    /// Times, ms, increasing.
    pub t: Vec<f64>,
    /// Values per sample.
    pub v: Vec<Vec<f64>>,
}

impl Series {
    /// Linear interpolation of column `c` at time t (clamped at the ends).
    pub fn at(&self, t: f64, c: usize) -> f64 {
        let n = self.t.len();
        if t <= self.t[0] {
            return self.v[0][c];
        }
        if t >= self.t[n - 1] {
            return self.v[n - 1][c];
        }
        let k = self.t.partition_point(|&x| x <= t);
        let (t0, t1) = (self.t[k - 1], self.t[k]);
        let a = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
        self.v[k - 1][c] * (1.0 - a) + self.v[k][c] * a
    }
    /// Angle interpolation of column `c` (radians), unwrapping across +-pi.
    pub fn angle_at(&self, t: f64, c: usize) -> f64 {
        let n = self.t.len();
        let k = self.t.partition_point(|&x| x <= t).clamp(1, n - 1);
        let (t0, t1) = (self.t[k - 1], self.t[k]);
        let a = if t1 > t0 {
            ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (y0, y1) = (self.v[k - 1][c], self.v[k][c]);
        let d = wrap(y1 - y0);
        wrap(y0 + a * d)
    }
    /// First and last time.
    pub fn span(&self) -> (f64, f64) {
        (self.t[0], *self.t.last().unwrap())
    }
}

/// Wrap an angle to [-pi, pi).
pub fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    (a + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI
}

/// A recording.
#[derive(Clone, Debug)]
pub struct Recording {
    /// ToF frames in time order.
    pub tof: Vec<StampedFrame>,
    /// State estimate: columns x, y, z (m), yaw (rad).
    pub estimate: Series,
    /// Vicon bodies by name: columns x, y, z (m), yaw (rad), on the rebuilt time.
    pub vicon: Vec<(String, Series)>,
}

impl Recording {
    /// The Vicon series of a body.
    pub fn body(&self, name: &str) -> Option<&Series> {
        self.vicon.iter().find(|(n, _)| n == name).map(|(_, s)| s)
    }
}

fn read(dir: &Path, name: &str) -> Result<String> {
    let p = dir.join(name);
    std::fs::read_to_string(&p).with_context(|| format!("cannot read {}", p.display()))
}

fn nums(line: &str, file: &str, ln: usize) -> Result<Vec<f64>> {
    line.split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| anyhow!("{file} line {}: {s:?} is not a number", ln + 1))
        })
        .collect()
}

/// Parse `state_ToF.csv`: frames of 65 lines (`timestamp,0,0`, then 64 zones).
pub fn parse_tof(text: &str) -> Result<Vec<StampedFrame>> {
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    if !lines.len().is_multiple_of(ZONES + 1) {
        bail!(
            "state_ToF.csv: {} lines, not a multiple of 65 (header + 64 zones per frame)",
            lines.len()
        );
    }
    let mut out = Vec::with_capacity(lines.len() / 65);
    for (f, chunk) in lines.chunks(ZONES + 1).enumerate() {
        let h = nums(chunk[0], "state_ToF.csv", f * 65)?;
        let mut frame = TofFrame::default();
        for z in 0..ZONES {
            let v = nums(chunk[z + 1], "state_ToF.csv", f * 65 + z + 1)?;
            if v.len() != 3 {
                bail!("state_ToF.csv line {}: expected 3 fields", f * 65 + z + 2);
            }
            frame.distance_mm[z] = v[0].clamp(i16::MIN as f64, i16::MAX as f64) as i16;
            frame.status[z] = v[2].clamp(0.0, 255.0) as u8;
        }
        out.push(StampedFrame { t: h[0], frame });
    }
    // A frame stamped like the next one belongs one 15 Hz period earlier.
    for k in (0..out.len().saturating_sub(1)).rev() {
        if out[k].t >= out[k + 1].t {
            out[k].t = out[k + 1].t - 1000.0 / 15.0;
        }
    }
    Ok(out)
}

fn quat_yaw(qw: f64, qx: f64, qy: f64, qz: f64) -> f64 {
    (2.0 * (qw * qz + qx * qy)).atan2(1.0 - 2.0 * (qy * qy + qz * qz))
}

/// Rebuild Vicon times from the row order: a line fitted to (row index, stamp) over the rows
/// before the trailing repeats of the last stamp.
pub fn rebuild_times(stamps: &[f64]) -> Vec<f64> {
    let n = stamps.len();
    let last = stamps[n - 1];
    let m = stamps.iter().position(|&s| s == last).unwrap_or(n).max(2);
    let k: Vec<f64> = (0..m).map(|i| i as f64).collect();
    let (a, b) = line_fit(&k, &stamps[..m]);
    (0..n).map(|i| a + b * i as f64).collect()
}

/// Least-squares line y = a + b x.
pub fn line_fit(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (my - b * mx, b)
}

/// Load a recording directory; Vicon time is shifted back by `vicon_lag_ms`.
pub fn load(dir: &Path, vicon_lag_ms: f64) -> Result<Recording> {
    let tof = parse_tof(&read(dir, "state_ToF.csv")?)?;
    if tof.is_empty() {
        bail!("{}: no ToF frames", dir.display());
    }
    let pos = read(dir, "state_Crazyflie_group00.csv")?;
    let att = read(dir, "state_Crazyflie_group01.csv")?;
    let mut yaw = Series::default();
    for (ln, l) in att
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.is_empty())
    {
        let v = nums(l, "state_Crazyflie_group01.csv", ln)?;
        if v.len() < 4 {
            bail!(
                "state_Crazyflie_group01.csv line {}: expected 4 fields",
                ln + 1
            );
        }
        yaw.t.push(v[0]);
        yaw.v.push(vec![v[3].to_radians()]);
    }
    let mut estimate = Series::default();
    for (ln, l) in pos
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.is_empty())
    {
        let v = nums(l, "state_Crazyflie_group00.csv", ln)?;
        if v.len() < 4 {
            bail!(
                "state_Crazyflie_group00.csv line {}: expected 7 fields",
                ln + 1
            );
        }
        if estimate.t.last().is_some_and(|&t| v[0] <= t) {
            continue;
        }
        estimate.t.push(v[0]);
        estimate.v.push(vec![v[1], v[2], v[3], 0.0]);
    }
    if estimate.t.len() < 2 || yaw.t.len() < 2 {
        bail!("{}: state estimate has fewer than 2 samples", dir.display());
    }
    for (t, v) in estimate.t.iter().zip(estimate.v.iter_mut()) {
        v[3] = yaw.angle_at(*t, 0);
    }
    let vic = read(dir, "state_Vicon.csv")?;
    let mut bodies: Vec<(String, Vec<f64>, Vec<Vec<f64>>)> = Vec::new();
    for (ln, l) in vic
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.is_empty())
    {
        let (name, rest) = l
            .split_once(',')
            .ok_or_else(|| anyhow!("state_Vicon.csv line {}: no fields", ln + 1))?;
        let v = nums(rest, "state_Vicon.csv", ln)?;
        if v.len() != 8 {
            bail!("state_Vicon.csv line {}: expected 9 fields", ln + 1);
        }
        let row = vec![v[1], v[2], v[3], quat_yaw(v[4], v[5], v[6], v[7])];
        match bodies.iter_mut().find(|b| b.0 == name) {
            Some(b) => {
                b.1.push(v[0]);
                b.2.push(row);
            }
            None => bodies.push((name.to_string(), vec![v[0]], vec![row])),
        }
    }
    let vicon = bodies
        .into_iter()
        .filter(|b| b.1.len() >= 2)
        .map(|(name, stamps, v)| {
            let t = rebuild_times(&stamps)
                .into_iter()
                .map(|t| t - vicon_lag_ms)
                .collect();
            (name, Series { t, v })
        })
        .collect();
    Ok(Recording {
        tof,
        estimate,
        vicon,
    })
}

/// The flight of a recording: from the first to the last Vicon sample of `body` above
/// `z_min` metres (ms).
pub fn flight_span(s: &Series, z_min: f64) -> Option<(f64, f64)> {
    let first = s.v.iter().position(|v| v[2] > z_min)?;
    let last = s.v.iter().rposition(|v| v[2] > z_min)?;
    (last > first).then(|| (s.t[first], s.t[last]))
}
