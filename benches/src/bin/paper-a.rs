//! A driver for instruction counts and for timing two builds alternately (benches/README.md,
//! "Comparing two commits"): `simulate::run` on the paper's case A (3600 s at dt = 0.05 s,
//! summary only, one thread), `RUNS` times (10 by default) after one build of the model,
//! printing the fastest and the median wall time (the upper of the middle two for an even
//! `RUNS`). With `--histories` each run is
//! `simulate::simulate` instead, which builds the model and records every instant's histories
//! as `spardyn._native.simulate` does. `--tangent-interval N` runs with Newton's tangent every
//! `N` steps instead of the case's (1: every iteration). `SPARDYN_ISA` (`baseline`, `avx2` or
//! `avx512`) names the instruction set of the hot loops, the best the processor has without it.
//!
//! ```text
//! cargo build --release -p spardyn-benches --bin paper-a
//! target/release/paper-a 10                  # min, median (ms)
//! target/release/paper-a 1 --summary         # and the summary, to compare two builds' bits
//! target/release/paper-a 10 --histories      # recording the histories, as from Python
//! target/release/paper-a 10 --tangent-interval 1   # Newton's tangent at every iteration
//! perf stat -e instructions:u,cycles:u target/release/paper-a 6
//! SPARDYN_ISA=avx2 valgrind --tool=callgrind target/release/paper-a 1
//! cargo build --profile profiling -p spardyn-benches --bin paper-a   # with symbols, for
//!                                             # callgrind_annotate and perf: target/profiling/
//! ```
//!
//! Unlike criterion's `simulation/paper_a_3600s` it is one short process, so that builds of
//! two commits can be run alternately and counted under callgrind or `perf stat`.

// A command-line tool: its printed figures are what it is for.
#![allow(clippy::print_stdout)]

use std::process::ExitCode;
use std::time::Instant;

use spardyn_sim::instruction_set::{InstructionSet, named, within};
use spardyn_sim::model::Spar;
use spardyn_sim::reference::paper_a;
use spardyn_sim::simulate::{Monitor, run, simulate};

fn main() -> ExitCode {
    let mut runs = 10;
    let mut summary = false;
    let mut histories = false;
    let mut spec = paper_a();
    let mut arguments = std::env::args().skip(1);
    let positive = |text: Option<String>| {
        text.and_then(|t| t.parse::<usize>().ok())
            .filter(|&n| n > 0)
    };
    while let Some(argument) = arguments.next() {
        match argument.as_str() {
            "--summary" => summary = true,
            "--histories" => histories = true,
            "--tangent-interval" => match positive(arguments.next()) {
                Some(interval) => spec.simulation.tangent_interval = interval,
                None => return usage("the interval must be a positive integer"),
            },
            count => match positive(Some(count.to_owned())) {
                Some(count) => runs = count,
                None => return usage(&format!("RUNS must be a positive integer, not {count:?}")),
            },
        }
    }
    let instruction_set = match std::env::var("SPARDYN_ISA") {
        Ok(name) => match named("SPARDYN_ISA", &name) {
            Ok(isa) => isa,
            Err(error) => return usage(&error.to_string()),
        },
        Err(_) => InstructionSet::default(),
    };
    let spar = within(instruction_set, || Spar::build(&spec)).expect("the paper's case builds");
    let mut times = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let result = if histories {
            simulate(&spec, instruction_set, Monitor::default())
                .expect("the paper's case runs")
                .summary
        } else {
            within(instruction_set, || {
                run(&spar, &spec.simulation, Monitor::default(), |_| {})
            })
            .expect("the paper's case runs")
        };
        times.push(start.elapsed().as_secs_f64() * 1e3);
        last = Some(result);
    }
    times.sort_by(f64::total_cmp);
    println!("min {:.1} med {:.1} ms {runs}", times[0], times[runs / 2]);
    if summary {
        println!("{:?}", last.expect("at least one run"));
    }
    ExitCode::SUCCESS
}

fn usage(reason: &str) -> ExitCode {
    eprintln!("usage: paper-a [RUNS] [--summary] [--histories] [--tangent-interval N]: {reason}");
    ExitCode::FAILURE
}
