//! The README's synopses against the tool: every option of every subcommand's `--help` is in
//! its synopsis (and no option the tool lacks), and every default `--help` shows is the one in
//! the README's option table, written the same way.

mod common;
use common::mclsim;

const COMMANDS: [&str; 11] = [
    "run",
    "diff",
    "profile",
    "localize",
    "fit-sensors",
    "import-recording",
    "merge",
    "memory",
    "gate",
    "placement",
    "power",
];

/// The options (`--name`) in `text`.
fn options(text: &str) -> Vec<String> {
    let mut out: Vec<String> = text
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
        .filter(|w| w.starts_with("--") && w.len() > 2)
        .map(String::from)
        .collect();
    out.sort();
    out.dedup();
    out
}

/// The synopsis of `cmd` in the README: the lines of code blocks from `mclsim CMD ` up to the
/// next line that does not continue it (continuations are indented).
fn synopsis(readme: &str, cmd: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    for line in readme.lines() {
        if line.starts_with(&format!("mclsim {cmd} ")) || line == format!("mclsim {cmd}") {
            inside = true;
        } else if inside && !line.starts_with(' ') {
            inside = false;
        }
        if inside {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// (option, default) pairs of a `--help` text.
fn defaults(help: &str) -> Vec<(String, String)> {
    let mut out = vec![];
    let mut current = None;
    for line in help.lines() {
        let t = line.trim_start();
        if t.starts_with("--") {
            current = options(t.split_whitespace().next().unwrap_or("")).pop();
        }
        if let (Some(opt), Some(k)) = (&current, line.find("[default: ")) {
            let v = &line[k + 10..];
            let v = &v[..v.find(']').unwrap()];
            out.push((opt.clone(), v.to_string()));
        }
    }
    out
}

#[test]
fn synopses_list_every_option_and_the_same_defaults() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    for cmd in COMMANDS {
        let out = mclsim(&[cmd, "--help"]);
        assert!(out.status.success(), "{cmd} --help");
        let help = String::from_utf8(out.stdout).unwrap();
        let (options_part, _) = help.split_once("\nLists:").unwrap_or((&help, ""));
        // The options the help defines: the first word of its option lines.
        let in_help: Vec<String> = options_part
            .lines()
            .filter_map(|l| l.trim_start().strip_prefix("-h, ").or(Some(l.trim_start())))
            .filter(|l| l.starts_with("--"))
            .filter_map(|l| options(l.split_whitespace().next().unwrap()).pop())
            .filter(|o| o != "--help")
            .collect();
        let syn = synopsis(&readme, cmd);
        assert!(
            !syn.is_empty(),
            "no synopsis of `mclsim {cmd}` in the README"
        );
        let in_readme = options(&syn);
        for o in &in_help {
            assert!(
                in_readme.contains(o),
                "README synopsis of {cmd} lacks {o}:\n{syn}"
            );
        }
        for o in &in_readme {
            assert!(
                in_help.contains(o),
                "README synopsis of {cmd} has {o}, which `{cmd} --help` does not know"
            );
        }
        // The command's section (fit-sensors and import-recording live in localize's).
        let section = readme
            .split("\n## ")
            .find(|s| s.starts_with(&format!("`mclsim {cmd}`")))
            .unwrap_or(&readme);
        for (opt, default) in defaults(options_part) {
            let row = section
                .lines()
                .find(|l| l.starts_with(&format!("| `{opt}` |")))
                .unwrap_or_else(|| panic!("no README table row for {cmd} {opt}"));
            assert!(
                row.contains(&format!("`{default}`")),
                "{cmd} {opt}: --help says the default is {default}, the README row is {row}"
            );
        }
    }
}
