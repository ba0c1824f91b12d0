//! Heap memory of LeachateRobot instances, measured with a counting allocator, and the
//! native speed of the paper run. `cargo run --release -p leachate-robot --example footprint`
use fmu_src::{FmuModel, Instance};
use leachate_robot::LeachateRobot;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

struct Counting;
static LIVE: AtomicIsize = AtomicIsize::new(0);

// SAFETY: forwards to the system allocator and only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        LIVE.fetch_add(l.size() as isize, Ordering::Relaxed);
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Ordering::Relaxed);
        // SAFETY: p was allocated by System with layout l.
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static A: Counting = Counting;

fn live() -> isize {
    LIVE.load(Ordering::Relaxed)
}

fn instance(name: &str) -> Instance<LeachateRobot> {
    let guid = fmu_src::describe::guid::<LeachateRobot>();
    let mut i =
        Instance::<LeachateRobot>::new(name, &guid, true, None, false, Box::new(|_, _, _| {}))
            .unwrap();
    i.setup_experiment(None, 0.0, None);
    i.enter_initialization_mode();
    i.exit_initialization_mode();
    for k in 0..100 {
        i.do_step(k as f64 * 0.01, 0.01);
    }
    i
}

fn main() {
    let base = live();
    let first = instance("first");
    let with_table = live() - base;
    let mid = live();
    let second = instance("second");
    let per_instance = live() - mid;
    println!(
        "first instance incl. the shared variable table: {:.1} kB",
        with_table as f64 / 1e3
    );
    println!(
        "each further instance: {:.1} kB (stack struct {} B)",
        per_instance as f64 / 1e3,
        std::mem::size_of::<Instance<LeachateRobot>>()
    );
    drop(second);
    drop(first);
    println!("after freeing both: {} B still allocated", live() - base);

    let m = LeachateRobot::new();
    let mut times = vec![];
    for _ in 0..7 {
        let t0 = std::time::Instant::now();
        let mut sim = leachate_robot::Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
        for k in 0..4000 {
            sim.step(k as f64 * 0.01, 0.01, &m.inputs).unwrap();
        }
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let mut glue = vec![];
    for _ in 0..7 {
        let guid = fmu_src::describe::guid::<LeachateRobot>();
        let mut i =
            Instance::<LeachateRobot>::new("g", &guid, true, None, false, Box::new(|_, _, _| {}))
                .unwrap();
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        i.exit_initialization_mode();
        let t0 = std::time::Instant::now();
        for k in 0..4000 {
            i.do_step(k as f64 * 0.01, 0.01);
        }
        glue.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    glue.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "the same through the FMI glue (Instance::do_step, no FFI): median {:.1} ms",
        glue[3]
    );
    println!(
        "40 s paper run, hydraulics on, native: median {:.1} ms of 7 (min {:.1}, max {:.1}) → real-time factor {:.0}",
        times[3],
        times[0],
        times[6],
        40e3 / times[3]
    );
}
