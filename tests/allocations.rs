//! The right-hand side and the step loops allocate nothing: the number of
//! heap allocations of a run does not grow with its number of steps.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use hydrobody::vessel::reference::{v1, w1_initial_state};
use hydrobody::{simulate, Options, State};

struct Counting;

thread_local! {
    // Per thread: the test harness's own threads allocate as they please.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    ALLOCATIONS.with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_of(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn runs_allocate_the_same_whatever_their_length() {
    let vessel = v1();
    let t_eval: Vec<f64> = (0..=100).map(|k| f64::from(k) * 6.0).collect();
    let mut derivative_allocs = 0;
    let s = State::from([1.0, 2.0, 0.3, 2.0, 0.1, 0.01]);
    derivative_allocs += allocations_of(|| {
        for _ in 0..1000 {
            std::hint::black_box(vessel.derivative(0.0, &s));
        }
    });
    assert_eq!(derivative_allocs, 0);
    for (coarse, fine) in [
        (Options::rk4(0.1), Options::rk4(0.025)),
        (Options::rk45(1e-6, 1e-6), Options::rk45(1e-11, 1e-11)),
    ] {
        let run = |o: &Options| {
            let o = o.clone().with_t_eval(t_eval.clone());
            allocations_of(|| {
                std::hint::black_box(
                    simulate(&vessel, w1_initial_state(), (0.0, 600.0), &o, &[]).unwrap(),
                );
            })
        };
        // The clones of t_eval are made before counting starts.
        let (a, b) = (run(&coarse), run(&fine));
        assert_eq!(
            a, b,
            "{:?}: {a} allocations at the coarse setting, {b} at the fine one",
            coarse.method
        );
    }
}

#[test]
fn the_right_hand_side_in_a_current_and_a_wind_allocates_nothing() {
    use hydrobody::environment::current::Current;
    use hydrobody::forces::{BlendermannShip, Wind, WindCoefficients, WindParameters};
    let table = |x: f64| vec![x, 0.5 * x, -x, 0.2 * x];
    let wind = |coefficients| {
        Wind::try_from(WindParameters {
            speed: 12.0,
            coming_from: Some(0.4),
            coming_from_deg: None,
            frontal_area: 300.0,
            lateral_area: 1200.0,
            length: 80.0,
            rho_air: None,
            gusts: None,
            coefficients,
        })
        .unwrap()
    };
    let vessel = v1()
        .with_force(wind(WindCoefficients::Blendermann {
            ship: BlendermannShip::OffshoreSupply,
            s_l: 2.0,
        }))
        .with_force(wind(WindCoefficients::Table {
            angles_deg: vec![-180.0, -90.0, 0.0, 90.0],
            c_x: table(0.6),
            c_y: table(0.8),
            c_n: table(0.05),
        }))
        .with_current(Current::Function(std::sync::Arc::new(|t: f64| {
            ([0.5 * t.sin(), 0.2], [0.5 * t.cos(), 0.0])
        })));
    let s = State::from([1.0, 2.0, 0.3, 2.0, 0.1, 0.01]);
    let n = allocations_of(|| {
        for k in 0..1000 {
            std::hint::black_box(vessel.derivative(f64::from(k) * 0.01, &s));
        }
    });
    assert_eq!(n, 0);
}

/// An RK4 run that keeps every step knows its number of steps and sizes its
/// output once: the same allocations for 600 s and for 2,400 s, at dt = 0.1
/// and at 0.025 (6,000 to 96,000 points), forwards and backwards, from 0 or
/// from a time before it.
#[test]
fn an_rk4_run_keeping_every_step_sizes_its_output_once() {
    let vessel = v1();
    let run = |t0: f64, length: f64, dt: f64| {
        let o = Options::rk4(dt);
        allocations_of(|| {
            let span = (t0, t0 + length);
            std::hint::black_box(simulate(&vessel, w1_initial_state(), span, &o, &[]).unwrap());
        })
    };
    for (t0, d) in [(0.0, 1.0), (-300.0, 1.0), (300.0, -1.0)] {
        let short = run(t0, 600.0 * d, 0.1);
        for (length, dt) in [(2400.0, 0.1), (600.0, 0.025), (2400.0, 0.025)] {
            let n = run(t0, length * d, dt);
            assert_eq!(
                n, short,
                "from {t0} for {length} s at dt = {dt}: {n} allocations, {short} for 600 s at 0.1"
            );
        }
    }
}
