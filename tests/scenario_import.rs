//! The importer on a small real recording (tests/data/flights/A0-excerpt) and the sequence
//! format's round trip.

use mclsim::scenario::sequence::{from_csv, import_recording, to_csv};
use std::path::Path;

fn excerpt() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/flights/A0-excerpt"
    ))
}

#[test]
fn importer_reads_the_real_excerpt() {
    let seq = import_recording(excerpt()).unwrap();
    // 60 frames, all in flight; a few at the ends fall outside the Vicon span.
    assert!(
        seq.frames.len() >= 50 && seq.frames.len() <= 60,
        "{}",
        seq.frames.len()
    );
    let dt: Vec<f64> = seq.frames.windows(2).map(|w| w[1].t - w[0].t).collect();
    assert!(dt.iter().all(|&d| d > 0.0 && d < 0.2), "{dt:?}");
    let mean = dt.iter().sum::<f64>() / dt.len() as f64;
    assert!((mean - 1.0 / 15.0).abs() < 0.01, "{mean}");
    for f in &seq.frames {
        let t = f.truth.unwrap();
        // The drone flies along x towards the panel at x = 1.41 m, below it.
        assert!(t.x > -2.5 && t.x < 1.4 && t.y.abs() < 0.5, "{t:?}");
        assert!(f.front.is_some() && f.rear.is_none());
    }
    // The state estimate's yaw (degrees in the file) is converted to radians.
    assert!(seq.frames.iter().all(|f| f.odom.yaw.abs() < 0.5));
    // Central zones see the panel: valid ranges within the recording's span.
    let valid = seq
        .frames
        .iter()
        .filter(|f| matches!(f.front.unwrap().status[27], 5 | 9))
        .count();
    assert!(valid > seq.frames.len() / 2);
}

#[test]
fn sequences_round_trip_and_reject_bad_rows() {
    let seq = import_recording(excerpt()).unwrap();
    let text = to_csv(&seq);
    let back = from_csv(&seq.name, &text).unwrap();
    assert_eq!(back, seq);
    assert!(from_csv("x", "t_s\n")
        .unwrap_err()
        .to_string()
        .contains("not a sequence file"));
    let mut lines: Vec<&str> = text.lines().collect();
    let short = lines[2].rsplit_once(',').unwrap().0.to_string();
    lines[2] = &short;
    let e = from_csv("x", &lines.join("\n")).unwrap_err().to_string();
    assert!(e.contains("line 3") && e.contains("fields"), "{e}");
}
