//! The comparison of two runs: the `--json` outputs of `mclsim run`, `profile` or `placement`,
//! read into one model (configurations, each with its steps' cycles, its stall cycles by cause
//! and, when the run was profiled by function, its functions and collapsed stacks), matched
//! configuration by configuration, and compared: per step and per function the cycles before
//! and after, the change and the change in percent, and the stall causes that changed most.
//!
//! What is a step: on `run`, the whole run (`total`), each core and each marked region of each
//! core (`region R/core C`); on `profile` and `placement`, the MCL steps and their total
//! (cycles per update on the slowest worker). Configurations match by the fields that name them
//! (particles, cores, variant, placement, ...): a field that is the same in all of one file's
//! configurations and different in the other's (the placement, when comparing `--placement l1`
//! with `--placement l2`) is what the comparison is about and is left out of the match.

use crate::flame::folded::FunctionRow;
use emulator::counters::STALL_CAUSES;
use serde_json::{json, Map, Value};
use std::collections::{BTreeMap, BTreeSet};

/// What produced a JSON file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Run,
    Profile,
    Placement,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Run => "run",
            Kind::Profile => "profile",
            Kind::Placement => "placement",
        }
    }
}

/// One configuration of a file.
#[derive(Clone, Debug, Default)]
pub struct Config {
    /// The fields that name it.
    pub key: BTreeMap<String, String>,
    /// (step, cycles), in the file's order.
    pub steps: Vec<(String, f64)>,
    /// Stall cycles by cause.
    pub stalls: BTreeMap<String, f64>,
    /// The profile by function, if it was on.
    pub functions: Option<Vec<FunctionRow>>,
    pub folded: Option<BTreeMap<String, u64>>,
}

/// A file's configurations.
#[derive(Clone, Debug)]
pub struct Side {
    pub kind: Kind,
    pub configs: Vec<Config>,
}

fn text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn number(v: &Value, what: &str) -> Result<f64, String> {
    v.as_f64().ok_or_else(|| format!("{what} is not a number"))
}

/// The profile by function of a `flame` field.
fn flame(config: &mut Config, v: &Value) -> Result<(), String> {
    let bad = |what: &str| format!("its flame field has a bad {what}");
    let mut functions = Vec::new();
    for f in v["functions"]
        .as_array()
        .ok_or_else(|| bad("functions list"))?
    {
        let mut row = FunctionRow {
            name: f["function"]
                .as_str()
                .ok_or_else(|| bad("function"))?
                .into(),
            self_cycles: f["self_cycles"]
                .as_u64()
                .ok_or_else(|| bad("self_cycles"))?,
            total_cycles: f["total_cycles"]
                .as_u64()
                .ok_or_else(|| bad("total_cycles"))?,
            stalls: BTreeMap::new(),
        };
        for (cause, n) in f["stall_cycles"]
            .as_object()
            .ok_or_else(|| bad("stall_cycles"))?
        {
            let stall = STALL_CAUSES.iter().find(|&&s| s == cause);
            let n = n.as_u64().ok_or_else(|| bad("stall count"))?;
            row.stalls
                .insert(stall.ok_or_else(|| bad("stall cause"))?, n);
        }
        functions.push(row);
    }
    let mut folded = BTreeMap::new();
    for s in v["folded"].as_array().ok_or_else(|| bad("folded list"))? {
        let stack = s["stack"].as_str().ok_or_else(|| bad("stack"))?;
        if stack.is_empty() || stack.contains(['\n', '\r']) {
            return Err(bad("stack"));
        }
        *folded.entry(stack.to_string()).or_insert(0) +=
            s["cycles"].as_u64().ok_or_else(|| bad("stack count"))?;
    }
    if config.stalls.is_empty() {
        for f in &functions {
            for (cause, &n) in &f.stalls {
                *config.stalls.entry(cause.to_string()).or_insert(0.0) += n as f64;
            }
        }
    }
    config.functions = Some(functions);
    config.folded = Some(folded);
    Ok(())
}

/// The fields of a row that name its configuration (those not in `measured`).
fn key_of(row: &Map<String, Value>, measured: &[&str]) -> BTreeMap<String, String> {
    row.iter()
        .filter(|(k, _)| !measured.contains(&k.as_str()))
        .map(|(k, v)| (k.clone(), text(v)))
        .collect()
}

/// A `run --json` output.
fn run(v: &Map<String, Value>) -> Result<Side, String> {
    let mut c = Config::default();
    for k in ["program", "isa", "model"] {
        if let Some(x) = v.get(k) {
            c.key.insert(k.into(), text(x));
        }
    }
    c.steps
        .push(("total".into(), number(&v["cycles"], "cycles")?));
    for core in v["cores"].as_array().ok_or("its cores are not a list")? {
        let n = text(&core["core"]);
        c.steps.push((
            format!("core {n}"),
            number(&core["cycles"], "a core's cycles")?,
        ));
        for s in STALL_CAUSES {
            if let Some(x) = core.get(s) {
                *c.stalls.entry(s.into()).or_insert(0.0) += number(x, s)?;
            }
        }
    }
    for r in v["regions"]
        .as_array()
        .ok_or("its regions are not a list")?
    {
        let name = format!("region {}/core {}", text(&r["region"]), text(&r["core"]));
        c.steps
            .push((name, number(&r["cycles"], "a region's cycles")?));
    }
    if let Some(f) = v.get("flame") {
        flame(&mut c, f)?;
    }
    Ok(Side {
        kind: Kind::Run,
        configs: vec![c],
    })
}

/// The rows of a `profile --json` output: one per configuration and step.
fn profile(rows: &[Value]) -> Result<Side, String> {
    let measured = [
        "step",
        "cycles",
        "ns_per_particle",
        "paper_ns_per_particle",
        "flame",
    ];
    let mut configs: Vec<Config> = Vec::new();
    for r in rows {
        let o = r.as_object().ok_or("a row is not an object")?;
        let key = key_of(o, &measured);
        let k = match configs.iter().position(|c| c.key == key) {
            Some(k) => k,
            None => {
                configs.push(Config {
                    key,
                    ..Config::default()
                });
                configs.len() - 1
            }
        };
        let c = &mut configs[k];
        c.steps
            .push((text(&o["step"]), number(&o["cycles"], "a row's cycles")?));
        if let Some(f) = o.get("flame") {
            flame(c, f)?;
        }
    }
    Ok(Side {
        kind: Kind::Profile,
        configs,
    })
}

/// The rows of a `placement --json` output: one per placement (those that fit are compared).
fn placement(rows: &[Value]) -> Result<Side, String> {
    let measured = [
        "fits",
        "cycles",
        "ns_per_particle",
        "stalls_per_update",
        "l1_bytes",
        "l2_bytes",
        "map",
        "winner",
        "why",
        "reason",
    ];
    let mut configs = Vec::new();
    for r in rows {
        let o = r.as_object().ok_or("a row is not an object")?;
        if o.get("fits") != Some(&Value::Bool(true)) {
            continue;
        }
        let mut c = Config {
            key: key_of(o, &measured),
            ..Config::default()
        };
        for (step, v) in o["cycles"]
            .as_object()
            .ok_or("a row's cycles are not an object")?
        {
            c.steps.push((step.clone(), number(v, "a step's cycles")?));
        }
        if let Some(s) = o.get("stalls_per_update").and_then(Value::as_object) {
            for (cause, v) in s {
                c.stalls.insert(cause.clone(), number(v, "a stall count")?);
            }
        }
        configs.push(c);
    }
    Ok(Side {
        kind: Kind::Placement,
        configs,
    })
}

/// Read a JSON output of run, profile or placement.
pub fn read(v: &Value) -> Result<Side, String> {
    let side = match v {
        Value::Object(o) if o.contains_key("program") && o.contains_key("cores") => run(o)?,
        // A shard of a sweep (`--shard K/N --json`).
        Value::Object(o) if o.contains_key("mclsim_shard") => {
            return read(o.get("rows").ok_or("a shard without rows")?);
        }
        Value::Array(rows) if rows.first().is_some_and(|r| r.get("step").is_some()) => {
            profile(rows)?
        }
        Value::Array(rows) if rows.first().is_some_and(|r| r.get("fits").is_some()) => {
            placement(rows)?
        }
        _ => {
            return Err(
                "not the --json output of mclsim run, profile or placement (no program and \
                 cores, no rows with a step or with fits)"
                    .into(),
            )
        }
    };
    if side.configs.is_empty() {
        return Err("it has no configuration to compare".into());
    }
    Ok(side)
}

/// One value before and after.
fn change(name: &str, before: f64, after: f64) -> Value {
    let percent = (before != 0.0).then(|| (after - before) / before * 100.0);
    json!({"name": name, "before": before, "after": after, "change": after - before,
           "percent": percent})
}

/// The comparison of two sides: matched configurations and those only on one side.
pub fn compare(a: &Side, b: &Side) -> Result<Value, String> {
    if a.kind != b.kind {
        return Err(format!(
            "the files are of different commands ({} and {}): compare run with run, profile \
             with profile, placement with placement",
            a.kind.name(),
            b.kind.name()
        ));
    }
    // Fields constant on each side but different between them: what the comparison is about.
    let constant = |s: &Side, k: &str| {
        let vals: BTreeSet<Option<&String>> = s.configs.iter().map(|c| c.key.get(k)).collect();
        (vals.len() == 1).then(|| vals.into_iter().next().flatten().cloned())
    };
    let fields: BTreeSet<&String> = a
        .configs
        .iter()
        .chain(&b.configs)
        .flat_map(|c| c.key.keys())
        .collect();
    let varied: BTreeSet<&String> = fields
        .into_iter()
        .filter(|k| match (constant(a, k), constant(b, k)) {
            (Some(x), Some(y)) => x != y,
            _ => false,
        })
        .collect();
    let matching = |c: &Config| -> BTreeMap<String, String> {
        c.key
            .iter()
            .filter(|(k, _)| !varied.contains(k))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect()
    };
    let mut pairs = Vec::new();
    let mut used = vec![false; b.configs.len()];
    let mut only_a = Vec::new();
    for ca in &a.configs {
        let key = matching(ca);
        let found = (0..b.configs.len()).find(|&j| !used[j] && matching(&b.configs[j]) == key);
        match found {
            Some(j) => {
                used[j] = true;
                pairs.push(pair(ca, &b.configs[j], &varied));
            }
            None => only_a.push(json!(ca.key)),
        }
    }
    if pairs.is_empty() {
        return Err("no configuration of the first file matches one of the second".into());
    }
    let only_b: Vec<Value> = (0..b.configs.len())
        .filter(|&j| !used[j])
        .map(|j| json!(b.configs[j].key))
        .collect();
    Ok(
        json!({"command": a.kind.name(), "pairs": pairs, "only_first": only_a,
              "only_second": only_b}),
    )
}

/// Most changed first (by size of the change), then by name.
fn by_change(rows: &mut [Value]) {
    let size = |v: &Value| v["change"].as_f64().unwrap_or(0.0).abs();
    rows.sort_by(|x, y| {
        size(y)
            .total_cmp(&size(x))
            .then_with(|| x["name"].as_str().cmp(&y["name"].as_str()))
    });
}

fn pair(a: &Config, b: &Config, varied: &BTreeSet<&String>) -> Value {
    let differs: Map<String, Value> = varied
        .iter()
        .map(|k| ((*k).clone(), json!([a.key.get(*k), b.key.get(*k)])))
        .collect();
    let mut steps = Vec::new();
    for (name, before) in &a.steps {
        if let Some((_, after)) = b.steps.iter().find(|s| &s.0 == name) {
            steps.push(change(name, *before, *after));
        }
    }
    let causes: BTreeSet<&String> = a.stalls.keys().chain(b.stalls.keys()).collect();
    let mut stalls: Vec<Value> = causes
        .into_iter()
        .map(|k| {
            let g = |s: &Config| s.stalls.get(k).copied().unwrap_or(0.0);
            change(k, g(a), g(b))
        })
        .collect();
    by_change(&mut stalls);
    let functions = match (&a.functions, &b.functions) {
        (Some(fa), Some(fb)) => {
            let names: BTreeSet<&str> = fa.iter().chain(fb).map(|f| f.name.as_str()).collect();
            let get = |fs: &[FunctionRow], n: &str| fs.iter().find(|f| f.name == n).cloned();
            let mut rows: Vec<Value> = names
                .into_iter()
                .map(|n| {
                    let (x, y) = (
                        get(fa, n).unwrap_or_default(),
                        get(fb, n).unwrap_or_default(),
                    );
                    let mut v = change(n, x.self_cycles as f64, y.self_cycles as f64);
                    v["total_before"] = json!(x.total_cycles);
                    v["total_after"] = json!(y.total_cycles);
                    let causes: BTreeSet<&&str> = x.stalls.keys().chain(y.stalls.keys()).collect();
                    let stalls: Map<String, Value> = causes
                        .into_iter()
                        .filter_map(|c| {
                            let d = *y.stalls.get(*c).unwrap_or(&0) as i64
                                - *x.stalls.get(*c).unwrap_or(&0) as i64;
                            (d != 0).then(|| (c.to_string(), json!(d)))
                        })
                        .collect();
                    v["stall_changes"] = json!(stalls);
                    v
                })
                .collect();
            by_change(&mut rows);
            json!(rows)
        }
        _ => Value::Null,
    };
    json!({"first": a.key, "second": b.key, "differs": differs, "steps": steps,
           "functions": functions, "stalls": stalls})
}

/// A number as the tables print it: whole numbers without decimals.
fn num(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x:.1}")
    }
}

fn signed(x: f64) -> String {
    if x > 0.0 {
        format!("+{}", num(x))
    } else {
        num(x)
    }
}

/// One table of changes (`rows` from [`change`]), at most `limit` rows.
fn table(out: &mut String, what: &str, rows: &[Value], limit: usize) {
    let w = rows
        .iter()
        .take(limit)
        .map(|r| r["name"].as_str().unwrap_or("").len())
        .max()
        .unwrap_or(0)
        .max(what.len());
    out.push_str(&format!(
        "  {what:<w$} {:>12} {:>12} {:>12} {:>8}\n",
        "before", "after", "change", "%"
    ));
    for r in rows.iter().take(limit) {
        let f = |k: &str| r[k].as_f64().unwrap_or(0.0);
        let pct = match r["percent"].as_f64() {
            Some(p) => format!("{p:+.1}%"),
            None if f("after") == 0.0 => "-".to_string(),
            None => "new".to_string(),
        };
        out.push_str(&format!(
            "  {:<w$} {:>12} {:>12} {:>12} {:>8}\n",
            r["name"].as_str().unwrap_or(""),
            num(f("before")),
            num(f("after")),
            signed(f("change")),
            pct
        ));
    }
    if rows.len() > limit {
        out.push_str(&format!(
            "  ({} more; --json lists all)\n",
            rows.len() - limit
        ));
    }
}

/// The comparison as text: per matched configuration its steps, its functions (self cycles,
/// most changed first) and its stall causes (most changed first).
pub fn render(c: &Value, first: &str, second: &str) -> String {
    let mut out = format!(
        "{} {first} -> {second}\n",
        c["command"].as_str().unwrap_or("")
    );
    let label = |k: &Value| {
        k.as_object()
            .map(|o| {
                o.iter()
                    .map(|(k, v)| format!("{k} {}", text(v)))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default()
    };
    for p in c["pairs"].as_array().into_iter().flatten() {
        out.push_str(&format!("\nconfiguration: {}\n", label(&p["first"])));
        if let Some(d) = p["differs"].as_object().filter(|d| !d.is_empty()) {
            for (k, v) in d {
                out.push_str(&format!(
                    "compared: {k} {} -> {}\n",
                    text(&v[0]),
                    text(&v[1])
                ));
            }
        }
        let unit = if c["command"] == "run" {
            "cycles"
        } else {
            "cycles per update"
        };
        out.push_str(&format!("steps ({unit}):\n"));
        table(
            &mut out,
            "step",
            p["steps"].as_array().map_or(&[], Vec::as_slice),
            64,
        );
        if let Some(f) = p["functions"].as_array() {
            out.push_str("functions (self cycles of the whole run, most changed first):\n");
            table(&mut out, "function", f, 12);
        }
        if let Some(s) = p["stalls"].as_array().filter(|s| !s.is_empty()) {
            out.push_str("stall causes (cycles, most changed first):\n");
            table(&mut out, "cause", s, 10);
        }
    }
    for (which, k) in [("first", "only_first"), ("second", "only_second")] {
        for x in c[k].as_array().into_iter().flatten() {
            out.push_str(&format!("only in the {which} file: {}\n", label(x)));
        }
    }
    out
}
