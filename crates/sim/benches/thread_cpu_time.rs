//! A criterion measurement of the benchmark thread's CPU time, so that a figure "on one core" does
//! not grow when other processes share the machine's cores (wall time counts the waiting too).

use std::time::Duration;

use criterion::Throughput;
use criterion::measurement::{Measurement, ValueFormatter};

/// CPU time consumed by the calling thread (`CLOCK_THREAD_CPUTIME_ID`).
pub struct ThreadCpuTime;

fn thread_cpu_time() -> Duration {
    let mut time = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `time` is a valid, writable timespec; the clock id is a constant Linux provides.
    let status = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut time) };
    assert_eq!(status, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    Duration::new(time.tv_sec as u64, time.tv_nsec as u32)
}

impl Measurement for ThreadCpuTime {
    type Intermediate = Duration;
    type Value = Duration;

    fn start(&self) -> Duration {
        thread_cpu_time()
    }

    fn end(&self, start: Duration) -> Duration {
        thread_cpu_time().saturating_sub(start)
    }

    fn add(&self, first: &Duration, second: &Duration) -> Duration {
        *first + *second
    }

    fn zero(&self) -> Duration {
        Duration::ZERO
    }

    fn to_f64(&self, value: &Duration) -> f64 {
        value.as_nanos() as f64
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuTimeFormatter
    }
}

/// Shows nanoseconds of CPU time in the unit that suits them.
struct CpuTimeFormatter;

impl ValueFormatter for CpuTimeFormatter {
    fn scale_values(&self, typical_nanoseconds: f64, values: &mut [f64]) -> &'static str {
        let (divisor, unit) = match typical_nanoseconds {
            t if t < 1e3 => (1.0, "ns (cpu)"),
            t if t < 1e6 => (1e3, "µs (cpu)"),
            t if t < 1e9 => (1e6, "ms (cpu)"),
            _ => (1e9, "s (cpu)"),
        };
        values.iter_mut().for_each(|value| *value /= divisor);
        unit
    }

    fn scale_throughputs(&self, _typical: f64, throughput: &Throughput, values: &mut [f64]) -> &'static str {
        let (count, unit) = match throughput {
            Throughput::Bits(count) => (*count, "bit/s (cpu)"),
            Throughput::Bytes(count) | Throughput::BytesDecimal(count) => (*count, "B/s (cpu)"),
            Throughput::Elements(count) | Throughput::ElementsAndBytes { elements: count, .. } => {
                (*count, "elem/s (cpu)")
            }
        };
        values.iter_mut().for_each(|nanoseconds| *nanoseconds = count as f64 * 1e9 / *nanoseconds);
        unit
    }

    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns"
    }
}

/// The bench's `main`: `$bench(criterion, clock)` timed once in wall time and once in the
/// thread's CPU time, `clock` naming which for the bench's title.
macro_rules! main_on_both_clocks {
    ($bench:ident) => {
        fn in_wall_time(criterion: &mut criterion::Criterion) {
            $bench(criterion, "wall time");
        }

        fn in_thread_cpu_time(criterion: &mut criterion::Criterion<thread_cpu_time::ThreadCpuTime>) {
            $bench(criterion, "thread cpu time");
        }

        criterion::criterion_group!(wall_time, in_wall_time);
        criterion::criterion_group! {
            name = cpu_time;
            config = criterion::Criterion::default().with_measurement(thread_cpu_time::ThreadCpuTime);
            targets = in_thread_cpu_time
        }
        criterion::criterion_main!(wall_time, cpu_time);
    };
}
