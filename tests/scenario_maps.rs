//! Maps: the exact EDT, the PGM + YAML round trip and clear errors on malformed files.

use kernels::edt::{scratch_len, squared_distance_transform};
use kernels::map::{OccupancyGrid, FREE, OCCUPIED, UNKNOWN};
use mclsim::scenario::map_io::{map_from_parts, parse_pgm, parse_yaml, read_map, write_map, Map};
use mclsim::scenario::maze::world;
use mclsim::scenario::tof_model::SimRng;

#[test]
fn edt_is_exact_against_brute_force() {
    let mut rng = SimRng::new(3);
    let mut m = Map::filled(37, 23, 0.05, (0.0, 0.0), FREE);
    for c in m.cells.iter_mut() {
        if rng.uniform() < 0.04 {
            *c = OCCUPIED;
        }
    }
    let g = m.geometry;
    let grid = OccupancyGrid::new(g, &m.cells).unwrap();
    let mut d2 = vec![0u32; g.cells()];
    let mut scratch = vec![0u32; scratch_len(&g)];
    squared_distance_transform(&grid, &mut d2, &mut scratch);
    let occ: Vec<(i64, i64)> = (0..g.cells())
        .filter(|&k| m.cells[k] == OCCUPIED)
        .map(|k| ((k % 37) as i64, (k / 37) as i64))
        .collect();
    for j in 0..23i64 {
        for i in 0..37i64 {
            let best = occ
                .iter()
                .map(|&(a, b)| (a - i).pow(2) + (b - j).pow(2))
                .min()
                .unwrap();
            assert_eq!(d2[(j * 37 + i) as usize] as i64, best, "cell ({i}, {j})");
        }
    }
}

#[test]
fn maps_round_trip_through_pgm_and_yaml() {
    let dir = std::env::temp_dir().join(format!("mclsim-map-{}", std::process::id()));
    let m = world();
    let yaml = write_map(&m, &dir, "maze").unwrap();
    let back = read_map(&yaml).unwrap();
    assert_eq!(back, m);
    assert!(m.cells.contains(&UNKNOWN));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn ascii_pgm_negate_and_thresholds() {
    let (w, h, px) = parse_pgm(b"P2\n# c\n3 2\n15\n0 15 8\n15 15 0\n").unwrap();
    assert_eq!((w, h), (3, 2));
    assert_eq!(px, vec![0, 255, 136, 255, 255, 0]);
    let y = parse_yaml("image: m.pgm\nresolution: 0.1\norigin: [1.0, -2.0, 0.0]\n").unwrap();
    let m = map_from_parts(&y, w, h, &px).unwrap();
    // Row 0 of the map is the bottom row of the image.
    assert_eq!(m.cells, vec![FREE, FREE, OCCUPIED, OCCUPIED, FREE, UNKNOWN]);
    assert_eq!(m.geometry.origin_y, -2.0);
    let y = parse_yaml("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n").unwrap();
    let m = map_from_parts(&y, w, h, &px).unwrap();
    assert_eq!(m.cells[2], FREE);
}

#[test]
fn malformed_files_give_one_clear_error() {
    let cases: &[(&[u8], &str)] = &[
        (b"P6\n2 2\n255\n", "magic number"),
        (b"P5\n2 x\n255\n", "height"),
        (b"P5\n2 2\n65535\n", "maxval"),
        (b"P5\n2 2\n255\n\x00\x00", "bytes of pixels"),
        (b"P2\n2 1\n255\n1\n", "pixels, expected 2"),
        (b"P2\n2 1\n9\n1 10\n", "exceeds maxval"),
        (b"P5\n0 2\n255\n", "empty"),
        (b"", "header ends early"),
    ];
    for (bytes, want) in cases {
        let e = parse_pgm(bytes).unwrap_err().to_string();
        assert!(e.contains(want), "{e:?} should mention {want:?}");
        assert!(!e.contains('\n'));
    }
    let yaml: &[(&str, &str)] = &[
        (
            "resolution: 0.05\norigin: [0, 0, 0]\n",
            "missing key `image`",
        ),
        (
            "image: a.pgm\norigin: [0, 0, 0]\n",
            "missing key `resolution`",
        ),
        (
            "image: a.pgm\nresolution: -1\norigin: [0, 0, 0]\n",
            "positive",
        ),
        (
            "image: a.pgm\nresolution: abc\norigin: [0, 0, 0]\n",
            "not a number",
        ),
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0]\n",
            "3 numbers",
        ),
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n",
            "yaw",
        ),
        ("image: a.pgm\nresolution: 0.05\norigin: 0\n", "[x, y, yaw]"),
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: scale\n",
            "trinary",
        ),
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfoo: 1\n",
            "unsupported key",
        ),
        ("image a.pgm\n", "key: value"),
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.9\n",
            "free_thresh",
        ),
    ];
    for (text, want) in yaml {
        let e = parse_yaml(text).unwrap_err().to_string();
        assert!(e.contains(want), "{e:?} should mention {want:?}");
    }
    let more: &[(&str, &str)] = &[
        (
            "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 7\n",
            "YAML line 4: duplicate key `resolution` (first on line 2)",
        ),
        (
            "image:\nresolution: 0.05\norigin: [0, 0, 0]\n",
            "YAML line 1: image is empty",
        ),
        (
            "image: \"\" # none\nresolution: 0.05\norigin: [0, 0, 0]\n",
            "YAML line 1: image is empty",
        ),
        (
            "image: \"a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
            "YAML line 1: image: the quote \" is not closed",
        ),
        (
            "image: 'a.pgm' b\nresolution: 0.05\norigin: [0, 0, 0]\n",
            "YAML line 1: image: text after the closing quote",
        ),
        (
            "image: a.pgm\nresolution: x # m\norigin: [0, 0, 0]\n",
            "YAML line 2: resolution is \"x\", not a number",
        ),
    ];
    for (text, want) in more {
        let e = parse_yaml(text).unwrap_err().to_string();
        assert!(e.contains(want), "{e:?} should mention {want:?}");
    }
    let missing = read_map(std::path::Path::new("/nonexistent/map.yaml")).unwrap_err();
    assert!(format!("{missing:#}").contains("cannot read"));
}

#[test]
fn yaml_comments_and_quotes() {
    let y = |t: &str| parse_yaml(t).unwrap();
    let tail = "resolution: 0.05 # metres\norigin: [1, 2, 0] # corner\n# the end\n";
    for (image, want) in [
        ("\"my#map.pgm\"", "my#map.pgm"),
        ("'my #map.pgm' # quoted", "my #map.pgm"),
        ("my#map.pgm", "my#map.pgm"),
        ("map.pgm # plain", "map.pgm"),
        ("\"map.pgm\"", "map.pgm"),
    ] {
        let m = y(&format!("image: {image}\n{tail}"));
        assert_eq!(m.image, want, "{image}");
        assert_eq!((m.resolution, m.origin), (0.05, (1.0, 2.0)));
    }
}
