//! Scene time: wall-clock by default, or a fixed 1/60 s a frame when the
//! run is scripted (`--frames`), so a screenshot is the same every run and
//! comparable with `cena render --time`.

/// The step of fixed-step runs, and of `[` / `]` while paused.
pub const FRAME_STEP: f32 = 1.0 / 60.0;
const MIN_SPEED: f32 = 1.0 / 64.0;
const MAX_SPEED: f32 = 64.0;

/// Scene time and how it advances: speed, pause and the fixed step.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    /// Scene seconds.
    pub time: f32,
    /// Scene seconds per real second.
    pub speed: f32,
    /// Time stands still (the camera still moves).
    pub paused: bool,
    /// `Some(step)`: every frame is this long, whatever the wall clock says.
    fixed: Option<f32>,
}

impl Clock {
    /// A clock at `start` seconds; `fixed_step`: each frame is 1/60 s whatever the wall clock says (scripted runs).
    pub fn new(start: f32, fixed_step: bool) -> Self {
        Self {
            time: start,
            speed: 1.0,
            paused: false,
            fixed: fixed_step.then_some(FRAME_STEP),
        }
    }

    /// The real seconds this frame stands for (camera motion uses it even
    /// while the scene is paused).
    pub fn frame_dt(&self, wall_dt: f32) -> f32 {
        // A long stall (a breakpoint, a dragged window) must not fling the camera.
        self.fixed.unwrap_or(wall_dt.clamp(0.0, 0.25))
    }

    /// Advances scene time by one frame of `dt` real seconds.
    pub fn advance(&mut self, dt: f32) {
        if !self.paused {
            self.time += dt * self.speed;
        }
    }

    /// Space: pause or run.
    pub fn toggle_pause(&mut self) {
        self.paused = !self.paused;
    }

    /// `+`: twice as fast (up to 64×).
    pub fn faster(&mut self) {
        self.speed = (self.speed * 2.0).min(MAX_SPEED);
    }

    /// `-`: half as fast (down to 1/64).
    pub fn slower(&mut self) {
        self.speed = (self.speed * 0.5).max(MIN_SPEED);
    }

    /// `[` and `]`: one 1/60 s frame of scene time, only while paused (while
    /// running, time moves anyway and a step would be lost in it).
    pub fn step(&mut self, frames: i32) {
        if self.paused {
            self.time = (self.time + frames as f32 * FRAME_STEP).max(0.0);
        }
    }

    /// Whether each frame is a fixed 1/60 s.
    pub fn is_fixed(&self) -> bool {
        self.fixed.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_step_ignores_the_wall_clock() {
        let mut c = Clock::new(2.0, true);
        for _ in 0..60 {
            let dt = c.frame_dt(0.5);
            c.advance(dt);
        }
        assert!((c.time - 3.0).abs() < 1e-4, "time {}", c.time);
    }

    #[test]
    fn wall_clock_is_clamped_against_stalls() {
        let c = Clock::new(0.0, false);
        assert_eq!(c.frame_dt(0.01), 0.01);
        assert_eq!(c.frame_dt(10.0), 0.25);
        assert_eq!(c.frame_dt(-1.0), 0.0);
    }

    #[test]
    fn pause_speed_and_steps() {
        let mut c = Clock::new(0.0, true);
        c.faster();
        c.advance(1.0);
        assert_eq!(c.time, 2.0);
        c.step(1);
        assert_eq!(c.time, 2.0, "steps only while paused");
        c.toggle_pause();
        c.advance(1.0);
        assert_eq!(c.time, 2.0);
        c.step(3);
        assert!((c.time - 2.05).abs() < 1e-5);
        c.step(-1000);
        assert_eq!(c.time, 0.0, "never before the start");
        for _ in 0..20 {
            c.slower();
        }
        assert_eq!(c.speed, MIN_SPEED);
    }
}
