//! Many instances in parallel threads: 64 instances stepped from 4 threads give results
//! bit-identical to a lone instance (no global mutable state, fmi2-rules T1).

mod fmi_support;

use fmi_support::*;
use omega_cable::fmi::abi::Status;

const STEPS: usize = 48; // 1800 s steps over a day

#[test]
fn sixty_four_instances_on_four_threads_match_a_lone_instance() {
    let lone = Fmu::initialized("lone");
    let reference = run(&lone, STEPS);
    drop(lone);

    let results: Vec<Vec<Vec<Vec<u64>>>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|k| {
                scope.spawn(move || {
                    let fmus: Vec<Fmu> = (0..16)
                        .map(|i| Fmu::initialized(&format!("t{k}i{i}")))
                        .collect();
                    // interleave the instances of this thread step by step
                    let h = 86400.0 / STEPS as f64;
                    let mut traces: Vec<Vec<Vec<u64>>> =
                        fmus.iter().map(|f| vec![f.all_reals()]).collect();
                    for n in 0..STEPS {
                        for (f, trace) in fmus.iter().zip(traces.iter_mut()) {
                            let s = f.do_step(n as f64 * h, h);
                            assert!(
                                s == Status::Ok || s == Status::Warning,
                                "{:?}",
                                f.sink.messages()
                            );
                            trace.push(f.all_reals());
                        }
                    }
                    traces
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut count = 0;
    for thread in &results {
        for trace in thread {
            assert_eq!(trace, &reference);
            count += 1;
        }
    }
    assert_eq!(count, 64);
}
