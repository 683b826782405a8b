//! A fuzz target for the scenario parser, as a proptest harness (cargo-fuzz
//! needs a nightly toolchain): arbitrary bytes, and valid scenarios mutated
//! key by key, line by line and byte by byte. The property: `from_toml`
//! returns a scenario or an error naming where the file is wrong, and never
//! panics; a scenario it accepts runs to a truthful status with finite
//! states.
//!
//! CI runs it longer than the default 64 cases, on the unoptimised build
//! the suite has just made (about three minutes on two cores, where a
//! release build would take over a quarter of an hour to save them):
//! `PROPTEST_CASES=4000 cargo test --test behaviour fuzz_scenario::`.

use hydrobody::{simulate, Error, Options, Scenario};
use proptest::prelude::*;

/// The default scenario with a rudder and a spring, so that every force
/// table and angle key is there to mutate.
fn seed() -> String {
    format!(
        "{}\n[[forces]]\ntype = \"rudder\"\npoint = [-30.0, 0.0]\narea = 10.0\nrho = 1025.0\n\
         lift_slope = 3.0\nangle_deg = 5.0\n\n[[forces]]\ntype = \"spring\"\npoint = [0.0, 0.0]\n\
         anchor = [100.0, 0.0]\nstiffness = 1.0e3\nrest_length = 50.0\n",
        hydrobody::scenario::DEFAULT_SCENARIO
    )
}

/// Values a hostile file might hold.
fn hostile_value() -> impl Strategy<Value = String> {
    const FIXED: [&str; 13] = [
        "nan",
        "inf",
        "-inf",
        "1e308",
        "1e-308",
        "0",
        "-1",
        "1e15",
        "18446744073709551615",
        "\"20\"",
        "[1, 2, 3]",
        "{ a = 1 }",
        "true",
    ];
    prop_oneof![
        proptest::sample::select(&FIXED[..]).prop_map(str::to_string),
        any::<f64>().prop_map(|x| format!("{x:?}")),
        any::<i64>().prop_map(|x| x.to_string()),
    ]
}

/// The property: an accepted scenario runs (when its span is short enough
/// to run here) to a truthful status; a refused one says where.
fn check(text: &str) {
    match Scenario::from_toml(text) {
        Ok(sc) => {
            // Run what is cheap to run here, with its steps bounded (the
            // limits on the rest are the options' own, tested elsewhere).
            let (t0, t1) = sc.t_span;
            let bounded = Options {
                max_steps: Some(sc.options.max_steps.unwrap_or(usize::MAX).min(5_000)),
                dense_output: true,
                ..sc.options.clone()
            };
            if (t1 - t0).abs() <= 1.0e4 {
                let run = simulate(&sc.vessel, sc.state0, sc.t_span, &bounded, &[])
                    .expect("a validated scenario runs");
                assert!(run.y.iter().all(|s| s.iter().all(|x| x.is_finite())));
                let _ = hydrobody::scenario::summarise(&sc.vessel, &run);
            }
        }
        Err(Error::Scenario { .. }) => {}
        Err(other) => panic!("not a scenario error: {other:?}"),
    }
}

/// 64 cases by default (the suite's quick pass); `PROPTEST_CASES` for more.
fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64);
    ProptestConfig::with_cases(cases)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_bytes_are_answered(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn a_value_replaced_is_answered(line in 0usize..80, value in hostile_value()) {
        let text = seed();
        let lines: Vec<String> = text
            .lines()
            .enumerate()
            .map(|(i, l)| match l.split_once('=') {
                Some((key, _)) if i == line => format!("{key}= {value}"),
                _ => l.to_string(),
            })
            .collect();
        check(&lines.join("\n"));
    }

    #[test]
    fn a_line_dropped_or_doubled_is_answered(line in 0usize..80, double in any::<bool>()) {
        let mut lines: Vec<&str> = seed().leak().lines().collect();
        if line < lines.len() {
            if double {
                lines.insert(line, lines[line]);
            } else {
                lines.remove(line);
            }
        }
        check(&lines.join("\n"));
    }

    #[test]
    fn bytes_flipped_are_answered(edits in proptest::collection::vec((0usize..1200, any::<u8>()), 1..6)) {
        let mut bytes = seed().into_bytes();
        for (at, b) in edits {
            if at < bytes.len() {
                bytes[at] = b;
            }
        }
        check(&String::from_utf8_lossy(&bytes));
    }
}
