//! The wall time of the pipeline's stages, for the timings line and the JSON `timings`.

use std::time::Instant;

use bemrom::report::Timing;

/// Records the wall time of each stage as the pipeline announces it.
pub struct StageTimer {
    start: Instant,
    marks: Vec<(String, Instant)>,
}

impl StageTimer {
    pub fn new() -> Self {
        StageTimer { start: Instant::now(), marks: Vec::new() }
    }
    pub fn stage(&mut self, name: &str) {
        self.marks.push((name.to_string(), Instant::now()));
    }
    /// Milliseconds per stage (the report's unit), then the total.
    pub fn finish(&self) -> Vec<Timing> {
        let ms = |t: Instant| 1e3 * (t - self.start).as_secs_f64();
        let starts: Vec<(String, f64)> = self.marks.iter().map(|(name, t)| (name.clone(), ms(*t))).collect();
        let end = ms(Instant::now());
        let mut out = bemrom::report::stage_durations(&starts, end);
        out.push(("total".into(), end));
        out
    }
}
