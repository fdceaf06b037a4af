//! The firmware's workload (`fw/src/workload.rs`) run on the host, for the bit-for-bit
//! comparison in `.ci/firmware.sh`.

#[path = "../../fw/src/workload.rs"]
mod workload;

struct Stdout;

impl core::fmt::Write for Stdout {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        print!("{s}");
        Ok(())
    }
}

fn main() {
    let mut ws = Box::new(ssmlp_core::dynamics::LewisWorkspace::EMPTY);
    if let Err(e) = workload::run(&mut Stdout, &mut ws) {
        eprintln!("workload failed: {e:?}");
        std::process::exit(1);
    }
}
