//! The record of a run as it goes: output points, events and the dense
//! output, fed one accepted step at a time by either stepper.

use nalgebra::SVector;

use super::events::{Event, Scan, Tracker};
use super::options::Options;
use super::solution::{DenseOutput, EventRecord, Segment};

/// What a step's record concluded.
pub(crate) enum Outcome {
    Continue,
    Terminal,
    EventFailed(String),
}

pub(crate) struct Recorder<'a, 'e, const N: usize> {
    direction: f64,
    t_eval: Option<&'a [f64]>,
    next: usize,
    pub t: Vec<f64>,
    pub y: Vec<SVector<f64, N>>,
    segments: Option<Vec<Segment<N>>>,
    tracker: Tracker<'a, 'e, N>,
}

impl<'a, 'e, const N: usize> Recorder<'a, 'e, N> {
    pub fn new(
        t0: f64,
        y0: &SVector<f64, N>,
        direction: f64,
        options: &'a Options,
        events: &'a [Event<'e, N>],
        capacity: usize,
    ) -> Result<Self, String> {
        let tracker = Tracker::new(events, t0, y0, options.event_samples, direction)?;
        let t_eval = options.t_eval.as_deref();
        let dense = options.dense_output;
        let cap = t_eval.map_or(capacity, <[f64]>::len);
        let mut r = Self {
            direction,
            t_eval,
            next: 0,
            t: Vec::with_capacity(cap),
            y: Vec::with_capacity(cap),
            segments: dense.then(Vec::new),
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

    /// Whether steps need a continuous extension (dense output, `t_eval`, events).
    pub fn needs_interpolant(&self) -> bool {
        self.segments.is_some() || self.t_eval.is_some() || !self.tracker.is_empty()
    }

    fn push(&mut self, t: f64, y: SVector<f64, N>) {
        self.t.push(t);
        self.y.push(y);
    }

    /// Records an accepted step ending at `(t_new, y_new)`. `seg` is its
    /// continuous extension, present when [`Recorder::needs_interpolant`].
    pub fn step(
        &mut self,
        t_new: f64,
        y_new: &SVector<f64, N>,
        seg: Option<Segment<N>>,
    ) -> Outcome {
        let Some(seg) = seg else {
            self.push(t_new, *y_new);
            return Outcome::Continue;
        };
        let (stop_t, terminal) = match self.tracker.scan(&seg, y_new) {
            Scan::Continue => (t_new, None),
            Scan::Terminal(t, y) => (t, Some(y)),
            Scan::Failed(msg) => return Outcome::EventFailed(msg),
        };
        let d = self.direction;
        match self.t_eval {
            Some(te) => {
                while self.next < te.len() && (te[self.next] - stop_t) * d <= 0.0 {
                    let t = te[self.next];
                    let y = if t == t_new { *y_new } else { seg.eval(t) };
                    self.push(t, y);
                    self.next += 1;
                }
            }
            None => match terminal {
                Some(y) => self.push(stop_t, y),
                None => self.push(t_new, *y_new),
            },
        }
        if let Some(s) = &mut self.segments {
            s.push(seg);
        }
        if terminal.is_some() {
            Outcome::Terminal
        } else {
            Outcome::Continue
        }
    }

    pub fn finish(self) -> Parts<N> {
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
