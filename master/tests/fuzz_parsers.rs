//! Property test of the two text parsers a user feeds directly: `master::ssp::ssd::parse`
//! (SystemStructure.ssd) and `master::scenario::Scenario::parse` (TOML scenarios). Valid
//! texts are mutated at random (byte deletions, insertions of random bytes and of markup and
//! keywords, duplicated and swapped slices, truncations, overwritten bytes), several
//! mutations stacked per input; every result must come back as `Ok` or `Err`, never as a
//! panic.
//!
//! The mutator is a small deterministic PRNG (SplitMix64), so a run is reproducible from its
//! seed (printed). By default each test runs a fixed number of inputs (about 5 s each in
//! release); `COSIM_FUZZ_SECONDS=600` runs each for that long instead, and
//! `COSIM_FUZZ_SEED=<n>` starts from another seed. A panic is minimized (chunks deleted while
//! it still panics), written to `$CARGO_TARGET_TMPDIR/fuzz-finding-<parser>.txt` and
//! reported with the reproducer.
//!
//! Two ignored tests document defects found with crafted (not random) inputs: deep nesting
//! overflowing the stack, and line numbering that is quadratic in the file size.

mod support;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::time::{Duration, Instant};

use master::scenario::Scenario;
use master::ssp::ssd;
use support::workspace_root;

/// Mutated SSD texts per default run (about 5 s in release on the project's 2-core machine).
const SSD_ITERATIONS: u64 = 80_000;
/// Mutated scenario texts per default run (about 5 s in release).
const SCENARIO_ITERATIONS: u64 = 375_000;
/// The default seed.
const SEED: u64 = 0x5eed_c051_2011;

/// SplitMix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// A length in 1..=max, short ones more likely.
    fn len(&mut self, max: usize) -> usize {
        let m = 1 + self.below(max.max(1));
        1 + self.below(m)
    }
}

/// Markup and syntax of both languages, and values parsers have to be careful with.
const TOKENS: &[&str] = &[
    "<",
    ">",
    "/>",
    "</",
    "\"",
    "'",
    "=",
    "&",
    "&amp;",
    "&lt;",
    "&#0;",
    "&#x110000;",
    "&bogus;",
    "<!--",
    "-->",
    "<![CDATA[",
    "]]>",
    "<?xml version=\"1.0\"?>",
    "<!DOCTYPE x>",
    ":",
    "ssd:",
    "ssv:",
    "ssc:",
    "xmlns:ssd=\"x\"",
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    ",",
    "#",
    "\\",
    "\\u",
    "\"\"\"",
    "'''",
    "\n",
    "\r\n",
    "\t",
    " ",
    "\0",
    "\u{feff}",
    "\u{fffd}",
    "é",
    "𝛿",
    "nan",
    "-nan",
    "inf",
    "-inf",
    "1e999",
    "-0.0",
    "0x10",
    "1_000",
    "9223372036854775808",
    "-9223372036854775809",
    "1979-05-27T07:32:00Z",
    "true",
    "false",
    "",
    ".",
    "..",
    "-",
    "+",
    "=",
    "==",
];

/// Names and attributes of the SSD and of the scenario, to recombine structure.
const KEYWORDS: &[&str] = &[
    "<ssd:System name=\"s\">",
    "</ssd:System>",
    "<ssd:Elements>",
    "</ssd:Elements>",
    "<ssd:Component name=\"c\" source=\"c.fmu\">",
    "</ssd:Component>",
    "<ssd:Connectors>",
    "</ssd:Connectors>",
    "<ssd:Connector name=\"x\" kind=\"input\"><ssc:Real/></ssd:Connector>",
    "<ssd:Connection startElement=\"c\" startConnector=\"y\" endConnector=\"x\"/>",
    "<ssd:ParameterBinding source=\"params.ssv\"/>",
    "<ssd:ParameterBinding prefix=\"c.\">",
    "<ssv:Parameter name=\"p\"><ssv:Real value=\"1\"/></ssv:Parameter>",
    "<ssv:Integer value=\"7\"/>",
    "<ssv:Boolean value=\"true\"/>",
    "<ssv:Enumeration value=\"2\"/>",
    "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"1\"/>",
    " version=\"1.0\"",
    " version=\"2.0\"",
    " kind=\"output\"",
    " kind=\"inout\"",
    " source=\"\"",
    " source=\"/\"",
    " source=\"params.ssv\"",
    "[experiment]",
    "[parameters]",
    "[[signal]]",
    "[[fault]]",
    "[record]",
    "[[plot]]",
    "target = \"heli.delta_lon\"",
    "kind = \"3211\"",
    "kind = \"table\"",
    "kind = \"sine_sweep\"",
    "file = \"table.csv\"",
    "file = \"\"",
    "file = \"/\"",
    "column = \"u\"",
    "interpolation = \"linear\"",
    "sweep = \"exponential\"",
    "mode = \"add\"",
    "step = 0.0",
    "stop = -1",
    "value = 1e308",
    "duration = 5e-324",
    "f0 = 1e308",
    "unit_time = 1e-300",
    "signals = []",
    "compat = \"fmpy\"",
    "algorithm = \"gauss-seidel\"",
    "\"heli.x\" = { a = 1 }",
    "\"heli.x\" = [1, 2]",
    "\"heli.x\" = 1979-05-27",
];

fn insert(b: &mut Vec<u8>, at: usize, bytes: &[u8]) {
    let at = at.min(b.len());
    b.splice(at..at, bytes.iter().copied());
}

/// One random mutation of `b`.
fn mutate_once(rng: &mut Rng, b: &mut Vec<u8>) {
    let n = b.len();
    match rng.below(9) {
        0 if n > 0 => {
            let at = rng.below(n);
            let len = rng.len(32).min(n - at);
            b.drain(at..at + len);
        }
        1 => {
            let bytes: Vec<u8> = (0..rng.len(8)).map(|_| rng.next() as u8).collect();
            insert(b, rng.below(n + 1), &bytes);
        }
        2 => {
            let t = TOKENS[rng.below(TOKENS.len())].as_bytes().to_vec();
            insert(b, rng.below(n + 1), &t);
        }
        3 => {
            let t = KEYWORDS[rng.below(KEYWORDS.len())].as_bytes().to_vec();
            insert(b, rng.below(n + 1), &t);
        }
        4 if n > 0 => {
            // Duplicate a slice somewhere else.
            let at = rng.below(n);
            let len = rng.len(256).min(n - at);
            let slice = b[at..at + len].to_vec();
            insert(b, rng.below(n + 1), &slice);
        }
        5 if n > 2 => {
            // Swap two non-overlapping slices.
            let (mut x, mut y) = (rng.below(n), rng.below(n));
            if x > y {
                std::mem::swap(&mut x, &mut y);
            }
            let lx = rng.len(128).min(y - x);
            let ly = rng.len(128).min(n - y);
            if lx > 0 && ly > 0 {
                let mut out = Vec::with_capacity(n);
                out.extend_from_slice(&b[..x]);
                out.extend_from_slice(&b[y..y + ly]);
                out.extend_from_slice(&b[x + lx..y]);
                out.extend_from_slice(&b[x..x + lx]);
                out.extend_from_slice(&b[y + ly..]);
                *b = out;
            }
        }
        6 if n > 0 => {
            b.truncate(rng.below(n));
        }
        7 if n > 0 => {
            let at = rng.below(n);
            b[at] = match rng.below(3) {
                0 => rng.next() as u8,
                1 => b[at] ^ (1 << rng.below(8)),
                _ => {
                    let set = b"<>\"'=/[]{}.-+0123456789eE\n";
                    set[rng.below(set.len())]
                }
            };
        }
        _ if n > 0 => {
            // Repeat one short slice many times (long names, deep brackets).
            let at = rng.below(n);
            let len = rng.len(8).min(n - at);
            let slice = b[at..at + len].repeat(1 + rng.below(64));
            insert(b, at, &slice);
        }
        _ => insert(b, 0, b"<"),
    }
}

/// A mutated copy of `seed`: 1 to 8 stacked mutations, kept within 4 times the seed's size.
fn mutate(rng: &mut Rng, seed: &str) -> String {
    let mut b = seed.as_bytes().to_vec();
    for _ in 0..1 + rng.below(8) {
        mutate_once(rng, &mut b);
    }
    b.truncate(4 * seed.len());
    String::from_utf8_lossy(&b).into_owned()
}

/// Whether `f(text)` panics (the panic message is silenced by the caller's hook).
fn panics(f: &dyn Fn(&str), text: &str) -> bool {
    catch_unwind(AssertUnwindSafe(|| f(text))).is_err()
}

/// Deletes chunks of `text` while `f` still panics on it.
fn minimize(f: &dyn Fn(&str), text: &str) -> String {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut best: Vec<char> = text.chars().collect();
    let mut chunk = best.len() / 2;
    while chunk > 0 {
        let mut at = 0;
        while at < best.len() {
            let end = (at + chunk).min(best.len());
            let candidate: String = best[..at].iter().chain(&best[end..]).collect();
            if panics(f, &candidate) {
                best = candidate.chars().collect();
            } else {
                at += chunk;
            }
        }
        chunk /= 2;
    }
    std::panic::set_hook(hook);
    best.into_iter().collect()
}

/// The run's budget: the iteration count, or `COSIM_FUZZ_SECONDS` of wall time.
enum Budget {
    Count(u64),
    Time(Duration),
}

fn budget(default: u64) -> Budget {
    match std::env::var("COSIM_FUZZ_SECONDS") {
        Ok(s) => Budget::Time(Duration::from_secs(
            s.parse()
                .expect("COSIM_FUZZ_SECONDS is a number of seconds"),
        )),
        Err(_) => Budget::Count(default),
    }
}

fn seed() -> u64 {
    std::env::var("COSIM_FUZZ_SEED")
        .map(|s| s.parse().expect("COSIM_FUZZ_SEED is a number"))
        .unwrap_or(SEED)
}

/// Fuzzes `parse` (true when it accepted the text) from `seeds`.
fn fuzz(name: &str, seeds: &[String], default: u64, parse: &dyn Fn(&str) -> bool) {
    for (i, s) in seeds.iter().enumerate() {
        assert!(parse(s), "{name}: seed {i} must be valid to start from");
    }
    let seed = seed();
    let mut rng = Rng(seed ^ name.len() as u64);
    let budget = budget(default);
    let started = Instant::now();
    let (mut count, mut accepted, mut slowest) = (0u64, 0u64, Duration::ZERO);
    let check = |text: &str| {
        let _ = parse(text);
    };
    loop {
        match budget {
            Budget::Count(n) if count >= n => break,
            Budget::Time(d) if count % 256 == 0 && started.elapsed() >= d => break,
            _ => {}
        }
        let which = rng.below(seeds.len());
        let text = mutate(&mut rng, &seeds[which]);
        let t = Instant::now();
        match catch_unwind(AssertUnwindSafe(|| parse(&text))) {
            Ok(ok) => accepted += u64::from(ok),
            Err(_) => {
                let small = minimize(&check, &text);
                let file =
                    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fuzz-finding-{name}.txt"));
                let _ = std::fs::write(&file, &small);
                panic!(
                    "{name} panicked on input {count} (seed {seed}); minimized reproducer \
                     ({} bytes, written to {}):\n{small:?}",
                    small.len(),
                    file.display()
                );
            }
        }
        slowest = slowest.max(t.elapsed());
        count += 1;
    }
    let elapsed = started.elapsed();
    println!(
        "fuzz {name}: {count} mutated inputs in {:.1} s ({:.0}/s), seed {seed}, {accepted} accepted, \
         {} refused, slowest {:.1} ms, no panic",
        elapsed.as_secs_f64(),
        count as f64 / elapsed.as_secs_f64(),
        count - accepted,
        slowest.as_secs_f64() * 1e3
    );
    // The mutations must exercise both outcomes, or the test would prove little.
    assert!(
        accepted > 0 && accepted < count,
        "{accepted} of {count} accepted"
    );
}

const SSD_WITH_BINDINGS: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="loop">
  <ssd:System name="root">
    <ssd:Connectors>
      <ssd:Connector name="phi_cmd" kind="input"><ssc:Real/></ssd:Connector>
      <ssd:Connector name="roll" kind="output"><ssc:Real/></ssd:Connector>
      <ssd:Connector name="flag" kind="inout"><ssc:Boolean/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="heli" type="application/x-fmu-sharedlibrary" source="resources/heli.fmu">
        <ssd:Connectors>
          <ssd:Connector name="phi" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lat" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="seed" kind="parameter"><ssc:Integer/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding><ssd:ParameterValues>
            <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
              <ssv:Parameter name="trim_speed"><ssv:Real value="10"/></ssv:Parameter>
              <ssv:Parameter name="seed"><ssv:Integer value="7"/></ssv:Parameter>
              <ssv:Parameter name="gyro_on"><ssv:Boolean value="true"/></ssv:Parameter>
              <ssv:Parameter name="label"><ssv:String value="a &amp; b"/></ssv:Parameter>
            </ssv:Parameters></ssv:ParameterSet>
          </ssd:ParameterValues></ssd:ParameterBinding>
          <ssd:ParameterBinding source="params.ssv" prefix="heli."/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="ctl" source="file:./pd_attitude.fmu">
        <ssd:Connectors>
          <ssd:Connector name="phi" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lat" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startConnector="phi_cmd" endElement="ctl" endConnector="phi_ref"/>
      <ssd:Connection startElement="ctl" startConnector="delta_lat" endElement="heli" endConnector="delta_lat"/>
      <ssd:Connection startElement="heli" startConnector="phi" endElement="ctl" endConnector="phi"/>
      <ssd:Connection startElement="heli" startConnector="phi" endConnector="roll"/>
    </ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="sys"><ssv:Parameters>
        <ssv:Parameter name="ctl.kp_lat"><ssv:Real value="0.03"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="5"/>
</ssd:SystemStructureDescription>
"#;

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="file">
  <ssv:Parameters>
    <ssv:Parameter name="heli.sensor_noise"><ssv:Real value="0.05"/></ssv:Parameter>
    <ssv:Parameter name="heli.imu_suspension"><ssv:Boolean value="0"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

const SCENARIO_EVERY_KIND: &str = r#"
description = "every kind"
[experiment]
start = 0.0
stop = 10.0
step = 0.01
algorithm = "gauss-seidel"
[parameters]
"heli.trim_speed" = 5
"heli.sensor_noise" = 0.05
"heli.gyro_on" = false
"heli.label" = "text"
[[signal]]
target = "heli.delta_col"
kind = "constant"
value = 0.01
mode = "add"
[[signal]]
target = "heli.eff_lat"
kind = "step"
start = 2.0
value = 0.5
initial = 1.0
[[signal]]
target = "delta_lon"
kind = "doublet"
start = 1.0
amplitude = 0.01
duration = 0.5
[[signal]]
target = "delta_lat"
kind = "3211"
start = 1.0
amplitude = 0.01
unit_time = 0.5
[[signal]]
target = "delta_ped"
kind = "sine_sweep"
start = 0.5
amplitude = 0.02
duration = 8.0
f0 = 0.1
f1 = 5.0
sweep = "exponential"
[[signal]]
target = "heli.wind_N"
kind = "table"
file = "table.csv"
column = "wind"
interpolation = "linear"
[[fault]]
target = "heli.eff_lon"
time = 5.0
value = 0.5
[record]
signals = ["heli.phi", "heli.theta"]
[[plot]]
title = "Attitude"
signals = ["heli.phi", "heli.theta"]
file = "attitude.png"
y_label = "rad"
"#;

const TABLE: &str = "time,wind\n0,0\n1,2.5\n2,-1\n5,0\n";

#[test]
fn mutated_ssd_texts_never_panic() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("params.ssv"), SSV).expect("write ssv");
    let heli = std::fs::read_to_string(workspace_root().join("systems/heli/SystemStructure.ssd"))
        .expect("systems/heli/SystemStructure.ssd");
    let seeds = vec![heli, SSD_WITH_BINDINGS.to_owned()];
    let base = dir.path().to_path_buf();
    fuzz("ssd", &seeds, SSD_ITERATIONS, &|text| {
        ssd::parse(text, "fuzz.ssd", &base).is_ok()
    });
}

#[test]
fn mutated_scenario_texts_never_panic() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("table.csv"), TABLE).expect("write table");
    let hover =
        std::fs::read_to_string(workspace_root().join("scenarios/hover_identification.toml"))
            .expect("scenarios/hover_identification.toml");
    let seeds = vec![hover, SCENARIO_EVERY_KIND.to_owned()];
    let base = dir.path().to_path_buf();
    fuzz("scenario", &seeds, SCENARIO_ITERATIONS, &|text| {
        Scenario::parse(text, &base).is_ok()
    });
}

#[test]
fn the_mutator_is_deterministic_and_changes_its_input() {
    let text = SSD_WITH_BINDINGS;
    let (mut a, mut b) = (Rng(7), Rng(7));
    let mut changed = 0;
    for _ in 0..1000 {
        let (x, y) = (mutate(&mut a, text), mutate(&mut b, text));
        assert_eq!(x, y);
        changed += usize::from(x != text);
    }
    assert!(changed > 950, "{changed} of 1000 mutated");
}

/// An SSD whose system holds `depth` nested elements.
fn nested(depth: usize) -> String {
    format!(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"deep\"><ssd:System name=\"s\">{}{}</ssd:System></ssd:SystemStructureDescription>",
        "<a>".repeat(depth),
        "</a>".repeat(depth)
    )
}

/// A tree 100 000 deep once overflowed the stack when dropped; now nesting beyond
/// `xml::MAX_DEPTH` is an error at its line.
#[test]
fn deeply_nested_xml_is_an_error_not_a_crash() {
    // Run in a child process: a stack overflow aborts the process, which is the defect.
    if std::env::var_os("COSIM_NESTING_CHILD").is_some() {
        match ssd::parse(&nested(100_000), "deep.ssd", Path::new(".")) {
            Ok(_) => println!("parsed"),
            Err(e) => println!("refused: {e}"),
        }
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args([
            "--exact",
            "deeply_nested_xml_is_an_error_not_a_crash",
            "--include-ignored",
            "--nocapture",
        ])
        .env("COSIM_NESTING_CHILD", "1")
        .output()
        .expect("run the child");
    assert!(
        out.status.success(),
        "parsing 100 000 nested elements crashed the process: {:?}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(
        said.contains("refused: ") && said.contains("nested more than 256 deep"),
        "{said}"
    );
}

/// An SSD with `n` system connectors and `n` connections.
fn wide(n: usize) -> String {
    let mut s = String::from(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"wide\">\n<ssd:System name=\"s\">\n<ssd:Connectors>\n",
    );
    for i in 0..n {
        s.push_str(&format!(
            "<ssd:Connector name=\"c{i}\" kind=\"input\"><ssc:Real/></ssd:Connector>\n"
        ));
    }
    s.push_str("</ssd:Connectors>\n<ssd:Connections>\n");
    for i in 0..n {
        s.push_str(&format!(
            "<ssd:Connection startConnector=\"c{i}\" endElement=\"x\" endConnector=\"u{i}\"/>\n"
        ));
    }
    s.push_str("</ssd:Connections>\n</ssd:System>\n</ssd:SystemStructureDescription>\n");
    s
}

/// The best of seven parse times (s): the least disturbed by other work on the machine.
fn parse_time(text: &str) -> f64 {
    (0..7)
        .map(|_| {
            let t = Instant::now();
            ssd::parse(text, "wide.ssd", Path::new(".")).expect("parses");
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// A complexity check, not a speed test: line numbers were once counted from the start of
/// the text for every XML event, which made a 2.9 MB SSD take 73 s.
#[test]
fn parse_time_is_linear_in_the_size_of_the_ssd() {
    let (small, large) = (wide(1_000), wide(10_000));
    let (ts, tl) = (parse_time(&small), parse_time(&large));
    println!(
        "{} bytes: {:.3} s; {} bytes: {:.3} s",
        small.len(),
        ts,
        large.len(),
        tl
    );
    // Ten times the text: linear is about 10 times the time, quadratic about 100 times.
    // Measured 12 times beside a two-worker campaign and 31 times (best of three) with four
    // jobs on the two cores, so the bound sits between that and quadratic.
    assert!(tl < 50.0 * ts.max(1e-4), "{ts} s -> {tl} s");
}
