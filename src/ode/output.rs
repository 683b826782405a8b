//! The record of a run as it goes: output points, events and the dense
//! output, fed one accepted step at a time by either stepper.

use nalgebra::SVector;

use super::events::{Event, Scan, Tracker};
use super::options::{Options, MAX_DENSE_SEGMENTS, MAX_OUTPUT_POINTS};
use super::solution::{DenseOutput, EventRecord, Segment, Status};

/// What a step's record concluded.
pub(crate) enum Outcome {
    Continue,
    Terminal,
    EventFailed(String),
    /// The record holds as many points or segments as a run may keep.
    Full(String),
}

impl Outcome {
    /// How the run ends, if this step ends it.
    pub fn end(self) -> Option<(Status, String)> {
        match self {
            Self::Continue => None,
            Self::Terminal => Some((Status::Event, "a terminal event occurred".into())),
            Self::EventFailed(msg) => Some((Status::EventFailed, msg)),
            Self::Full(msg) => Some((Status::OutputLimit, msg)),
        }
    }
}

pub(crate) struct Recorder<'a, 'e, const N: usize> {
    direction: f64,
    t_eval: Option<&'a [f64]>,
    /// Whether `t_eval` times fall inside steps (RK45) rather than on their
    /// ends (RK4, which lands on them).
    t_eval_inside_steps: bool,
    keep_steps: bool,
    next: usize,
    pub t: Vec<f64>,
    pub y: Vec<SVector<f64, N>>,
    /// The last point reached, when steps are not kept.
    last: Option<(f64, SVector<f64, N>)>,
    segments: Option<Vec<Segment<N>>>,
    tracker: Tracker<'e, N>,
}

impl<'a, 'e, const N: usize> Recorder<'a, 'e, N> {
    /// `t_eval_inside_steps`: whether output times need the interpolant;
    /// `steps_hint`: the number of steps expected (RK4 knows it), so that
    /// the output buffers are sized once.
    pub fn new(
        t0: f64,
        y0: &SVector<f64, N>,
        direction: f64,
        options: &'a Options,
        events: Vec<Event<'e, N>>,
        t_eval_inside_steps: bool,
        steps_hint: usize,
    ) -> Result<Self, String> {
        let tracker = Tracker::new(events, t0, y0, options.event_samples, direction)?;
        let t_eval = options.t_eval.as_deref();
        let cap = match t_eval {
            Some(te) => te.len(),
            None if options.keep_steps => steps_hint.saturating_add(1),
            None => 2,
        };
        let mut r = Self {
            direction,
            t_eval,
            t_eval_inside_steps,
            keep_steps: options.keep_steps,
            next: 0,
            t: Vec::with_capacity(cap),
            y: Vec::with_capacity(cap),
            last: None,
            segments: options.dense_output.then(Vec::new),
            tracker,
        };
        match t_eval {
            None => r.push(t0, *y0),
            Some(te) => {
                if te.first() == Some(&t0) {
                    r.push(t0, *y0);
                    r.next = 1;
                }
            }
        }
        Ok(r)
    }

    /// Whether steps need a continuous extension (dense output, events, or
    /// output times inside steps).
    pub fn needs_interpolant(&self) -> bool {
        self.segments.is_some()
            || !self.tracker.is_empty()
            || (self.t_eval.is_some() && self.t_eval_inside_steps)
    }

    /// Whether the step ending at `t_new` of a stepper whose output times
    /// fall inside its steps (Dormand-Prince) needs its continuous
    /// extension: for dense output, events, or an output time in the step
    /// (the next one is at or before `t_new`). A step that holds none
    /// records nothing from its extension, so it need not be built.
    #[inline(always)]
    pub fn needs_segment(&self, t_new: f64) -> bool {
        self.segments.is_some()
            || !self.tracker.is_empty()
            || self
                .t_eval
                .and_then(|te| te.get(self.next))
                .is_some_and(|&t| (t - t_new) * self.direction <= 0.0)
    }

    fn push(&mut self, t: f64, y: SVector<f64, N>) {
        self.t.push(t);
        self.y.push(y);
    }

    /// Records a step's end when every step is output. (When steps are not
    /// kept, the stepper hands its last state to [`Recorder::finish`]
    /// instead.)
    #[inline(always)]
    fn step_end(&mut self, t: f64, y: SVector<f64, N>) {
        if self.keep_steps {
            self.push(t, y);
        }
    }

    /// Records an accepted step ending at `(t_new, y_new)`. `seg` is its
    /// continuous extension, present when [`Recorder::needs_segment`]
    /// (the step holds no output time otherwise: recorded as a step end).
    ///
    /// The state comes by value, as does the one [`Recorder::finish`] takes:
    /// a stepper that lent a reference to its state to a function not inlined
    /// would have that state kept in memory through the whole loop.
    #[inline(always)]
    pub fn step(
        &mut self,
        t_new: f64,
        y_new: SVector<f64, N>,
        seg: Option<&Segment<N>>,
    ) -> Outcome {
        let outcome = match seg {
            None => {
                self.step_end_only(t_new, y_new);
                Outcome::Continue
            }
            Some(seg) => self.step_with_segment(t_new, y_new, seg),
        };
        // (A `t_eval` was bounded when the options were checked.)
        if self.t_eval.is_none() && self.t.len() >= MAX_OUTPUT_POINTS {
            return self.full(t_new);
        }
        outcome
    }

    /// The outcome of a record that may keep no more (checked after a step).
    #[cold]
    #[inline(never)]
    fn full(&self, t: f64) -> Outcome {
        Outcome::Full(format!(
            "kept {} output points, the most a run keeps \
             (hydrobody::ode::MAX_OUTPUT_POINTS); stopped at t = {t}; \
             ask for fewer (t_eval, or keep_steps = false)",
            self.t.len()
        ))
    }

    /// A step with no continuous extension: output times, if any, are step
    /// ends here (RK4 lands on them).
    #[inline(always)]
    fn step_end_only(&mut self, t_new: f64, y_new: SVector<f64, N>) {
        let d = self.direction;
        match self.t_eval {
            Some(te) => {
                while self.next < te.len() && (te[self.next] - t_new) * d <= 0.0 {
                    let t = te[self.next];
                    self.push(t, y_new);
                    self.next += 1;
                }
            }
            None => self.step_end(t_new, y_new),
        }
    }

    /// A step with its continuous extension: events, output times inside
    /// the step, the dense output.
    #[inline(never)]
    fn step_with_segment(
        &mut self,
        t_new: f64,
        y_new: SVector<f64, N>,
        seg: &Segment<N>,
    ) -> Outcome {
        let d = self.direction;
        let (stop_t, terminal) = match self.tracker.scan(seg, &y_new) {
            Scan::Continue => (t_new, None),
            Scan::Terminal(t, y) => (t, Some(y)),
            Scan::Failed(msg) => return Outcome::EventFailed(msg),
        };
        match self.t_eval {
            Some(te) => {
                while self.next < te.len() && (te[self.next] - stop_t) * d <= 0.0 {
                    let t = te[self.next];
                    let y = if t == t_new { y_new } else { seg.eval(t) };
                    self.push(t, y);
                    self.next += 1;
                }
            }
            None => match terminal {
                Some(y) if self.keep_steps => self.push(stop_t, y),
                Some(y) => self.last = Some((stop_t, y)),
                None => self.step_end(t_new, y_new),
            },
        }
        if let Some(s) = &mut self.segments {
            if s.len() >= MAX_DENSE_SEGMENTS {
                return Outcome::Full(format!(
                    "kept {} dense-output segments, the most a run keeps \
                     (hydrobody::ode::MAX_DENSE_SEGMENTS); stopped at t = {}",
                    s.len(),
                    seg.t_old()
                ));
            }
            s.push(seg.clone());
        }
        if terminal.is_some() {
            Outcome::Terminal
        } else {
            Outcome::Continue
        }
    }

    /// The record, given the stepper's last state `(t, y)` (output when steps
    /// are not kept, unless a terminal event ended the run earlier).
    pub fn finish(mut self, t: f64, y: SVector<f64, N>) -> Parts<N> {
        if !self.keep_steps && self.t_eval.is_none() {
            match self.last.take() {
                Some((te, ye)) => self.push(te, ye),
                None if self.t.last() != Some(&t) => self.push(t, y),
                None => {}
            }
        }
        Parts {
            t: self.t,
            y: self.y,
            events: self.tracker.records,
            dense: self.segments.map(|segments| DenseOutput {
                segments,
                direction: self.direction,
            }),
        }
    }
}

pub(crate) struct Parts<const N: usize> {
    pub t: Vec<f64>,
    pub y: Vec<SVector<f64, N>>,
    pub events: Vec<EventRecord<N>>,
    pub dense: Option<DenseOutput<N>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    type Y = SVector<f64, 1>;

    fn y(x: f64) -> Y {
        Y::new(x)
    }

    fn recorder<'a>(
        options: &'a Options,
        events: bool,
        inside: bool,
        direction: f64,
    ) -> Recorder<'a, 'static, 1> {
        let events = if events {
            vec![Event::new(|_, y: &Y| y[0] - 0.5)]
        } else {
            Vec::new()
        };
        Recorder::new(0.0, &y(0.0), direction, options, events, inside, 4).unwrap()
    }

    #[test]
    fn the_interpolant_is_needed_for_dense_output_events_or_output_inside_steps() {
        for bits in 0..16u8 {
            let (dense, events, t_eval, inside) =
                (bits & 1 != 0, bits & 2 != 0, bits & 4 != 0, bits & 8 != 0);
            let mut options = Options::rk4(0.1);
            options.dense_output = dense;
            if t_eval {
                options.t_eval = Some(vec![0.0, 1.0]);
            }
            let rec = recorder(&options, events, inside, 1.0);
            let expected = dense || events || (t_eval && inside);
            assert_eq!(rec.needs_interpolant(), expected, "bits {bits:04b}");
        }
    }

    #[test]
    fn a_step_needs_its_segment_when_the_next_output_time_is_in_it() {
        // t0 = 0 is recorded at once, so the next output time is the second.
        for d in [1.0, -1.0] {
            let options = Options::rk45(1e-6, 1e-9).with_t_eval(vec![0.0, d, 2.0 * d]);
            let rec = recorder(&options, false, true, d);
            assert_eq!(rec.t, vec![0.0]);
            assert!(!rec.needs_segment(0.5 * d), "d {d}");
            assert!(rec.needs_segment(d), "d {d}: on the step's end");
            assert!(rec.needs_segment(1.5 * d), "d {d}");
            // With no output times, only dense output or events need it.
            let plain = Options::rk45(1e-6, 1e-9);
            assert!(!recorder(&plain, false, true, d).needs_segment(0.5 * d));
            assert!(recorder(&plain, true, true, d).needs_segment(0.5 * d));
            let dense = Options::rk45(1e-6, 1e-9).with_dense_output();
            assert!(recorder(&dense, false, true, d).needs_segment(0.5 * d));
        }
        // Past the last output time, none is needed.
        let options = Options::rk45(1e-6, 1e-9).with_t_eval(vec![0.0, 1.0]);
        let mut rec = recorder(&options, false, true, 1.0);
        let _ = rec.step(1.0, y(1.0), None);
        assert!(!rec.needs_segment(2.0));
    }

    #[test]
    fn a_step_without_a_segment_records_the_output_times_it_reaches() {
        for d in [1.0, -1.0] {
            let options = Options::rk4(0.5).with_t_eval(vec![0.0, d, 2.0 * d, 3.0 * d]);
            let mut rec = recorder(&options, false, false, d);
            let _ = rec.step(0.5 * d, y(0.5), None);
            assert_eq!(rec.t, vec![0.0], "d {d}");
            let _ = rec.step(d, y(1.0), None);
            let _ = rec.step(2.5 * d, y(2.5), None);
            assert_eq!(rec.t, vec![0.0, d, 2.0 * d], "d {d}");
            // The output at a time inside the step is its end's state.
            assert_eq!(rec.y, vec![y(0.0), y(1.0), y(2.5)], "d {d}");
            let parts = rec.finish(3.0 * d, y(3.0));
            assert_eq!(parts.t, vec![0.0, d, 2.0 * d], "d {d}: finish adds none");
        }
    }

    #[test]
    fn without_output_times_every_step_end_or_only_the_last_is_kept() {
        let mut options = Options::rk4(0.5);
        let mut rec = recorder(&options, false, false, 1.0);
        for k in 1..=3 {
            let _ = rec.step(0.5 * f64::from(k), y(f64::from(k)), None);
        }
        assert_eq!(rec.t, vec![0.0, 0.5, 1.0, 1.5]);
        assert_eq!(rec.finish(1.5, y(3.0)).t.len(), 4);
        options.keep_steps = false;
        let mut rec = recorder(&options, false, false, 1.0);
        for k in 1..=3 {
            let _ = rec.step(0.5 * f64::from(k), y(f64::from(k)), None);
        }
        assert_eq!(rec.t, vec![0.0]);
        let parts = rec.finish(1.5, y(3.0));
        assert_eq!((parts.t, parts.y), (vec![0.0, 1.5], vec![y(0.0), y(3.0)]));
    }

    /// When steps are not kept, a run of no length ends with its one point
    /// (t0 is not repeated), and a terminal event's point is the run's last,
    /// not the end of the step it fell in, whether the event is met in the
    /// run's first step or a later one.
    #[test]
    fn without_kept_steps_the_last_point_is_the_end_or_the_terminal_event() {
        let mut options = Options::rk4(1.0);
        options.keep_steps = false;
        let parts = recorder(&options, false, false, 1.0).finish(0.0, y(0.0));
        assert_eq!((parts.t, parts.y), (vec![0.0], vec![y(0.0)]));
        // y = t over steps of 1 from t = 0, an event at y = 1.5 stopping it.
        let stop = vec![Event::new(|_, y: &Y| y[0] - 1.5).terminal(1)];
        let mut rec = Recorder::new(0.0, &y(0.0), 1.0, &options, stop, false, 4).unwrap();
        for k in 0..2 {
            let t = f64::from(k);
            let seg = Segment::Hermite {
                t_old: t,
                h: 1.0,
                ends: [y(t), y(t + 1.0), y(1.0), y(1.0)],
            };
            let outcome = rec.step(t + 1.0, y(t + 1.0), Some(&seg));
            assert_eq!(matches!(outcome, Outcome::Terminal), k == 1);
        }
        let parts = rec.finish(2.0, y(2.0));
        assert_eq!(parts.t.len(), 2, "{:?}", parts.t);
        assert!((parts.t[1] - 1.5).abs() < 1e-15 && (parts.y[1][0] - 1.5).abs() < 1e-15);
    }
}
