//! Events: roots of user functions `g(t, y)` located on the dense output.
//!
//! A root is a sign change of `g` inside a step, over the half-open interval
//! `(t_a, t_b]`. Each step is cut into [`Options::event_samples`](super::Options::event_samples)
//! subintervals, so that two roots inside one step (where `g` has the same
//! sign at both ends) are both found; each bracket is then narrowed on the
//! interpolant to a few ulp in `t` by the Illinois variant of regula falsi
//! with a bisection safeguard. A value exactly 0 at a sample point is a root
//! there, reported once: the next interval, which starts at that zero, cannot
//! report it again.

use nalgebra::SVector;

use super::solution::{EventRecord, Segment};

/// Which sign changes of an event function count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Direction {
    /// From negative to positive only (`direction = +1` in scipy).
    Rising,
    /// From positive to negative only (`direction = -1`).
    Falling,
    /// Both (`direction = 0`, the default).
    #[default]
    Either,
}

/// A boxed event function `g(t, y)`.
pub type EventFn<'e, const N: usize> = Box<dyn Fn(f64, &SVector<f64, N>) -> f64 + 'e>;

/// An event: a function `g(t, y)` whose roots are located and recorded, and
/// may stop the run.
pub struct Event<'e, const N: usize> {
    function: EventFn<'e, N>,
    direction: Direction,
    terminal: Option<usize>,
}

impl<const N: usize> std::fmt::Debug for Event<'_, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Event")
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .finish_non_exhaustive()
    }
}

impl<'e, const N: usize> Event<'e, N> {
    /// A non-terminal event counting both directions.
    pub fn new(function: impl Fn(f64, &SVector<f64, N>) -> f64 + 'e) -> Self {
        Self {
            function: Box::new(function),
            direction: Direction::Either,
            terminal: None,
        }
    }

    /// Count only sign changes in `direction`.
    #[must_use]
    pub fn direction(mut self, direction: Direction) -> Self {
        self.direction = direction;
        self
    }

    /// Stop the run at the `count`-th occurrence (`count >= 1`; 0 means never).
    #[must_use]
    pub fn terminal(mut self, count: usize) -> Self {
        self.terminal = (count > 0).then_some(count);
        self
    }

    /// The number of occurrences that stops the run, if it is terminal.
    #[must_use]
    pub fn terminal_count(&self) -> Option<usize> {
        self.terminal
    }

    /// The same function and direction, borrowed, stopping the run at the
    /// `count`-th occurrence (`None`: never): how a run made of several
    /// integrations carries a user's events across them.
    pub(crate) fn borrowed(&self, count: Option<usize>) -> Event<'_, N> {
        Event {
            function: Box::new(move |t, y| (self.function)(t, y)),
            direction: self.direction,
            terminal: count,
        }
    }

    /// The value `g(t, y)`.
    pub fn value(&self, t: f64, y: &SVector<f64, N>) -> f64 {
        (self.function)(t, y)
    }
}

/// A root found in one step.
#[derive(Debug, Clone, Copy)]
struct Root {
    t: f64,
    event: usize,
}

/// What a scan of one step concluded.
pub(crate) enum Scan<const N: usize> {
    Continue,
    /// A terminal event fired at `(t, y)`.
    Terminal(f64, SVector<f64, N>),
    /// An event function returned a non-finite value: the message says where.
    Failed(String),
}

/// The running state of the event functions over a run (which owns them:
/// a run of a batch's lane keeps its events beside its state).
pub(crate) struct Tracker<'e, const N: usize> {
    events: Vec<Event<'e, N>>,
    /// Last sampled value and its sign (-1, 0, +1) per event.
    last: Vec<(f64, i8)>,
    counts: Vec<usize>,
    pub records: Vec<EventRecord<N>>,
    roots: Vec<Root>,
    samples: usize,
    direction: f64,
}

fn sign(g: f64) -> i8 {
    if g > 0.0 {
        1
    } else if g < 0.0 {
        -1
    } else {
        0
    }
}

fn failed(i: usize, t: f64, g: f64) -> String {
    format!("event function {i} returned {g} at t = {t}")
}

impl<'e, const N: usize> Tracker<'e, N> {
    pub fn new(
        events: Vec<Event<'e, N>>,
        t0: f64,
        y0: &SVector<f64, N>,
        samples: usize,
        direction: f64,
    ) -> Result<Self, String> {
        let mut last = Vec::with_capacity(events.len());
        for (i, e) in events.iter().enumerate() {
            let g = e.value(t0, y0);
            if !g.is_finite() {
                return Err(failed(i, t0, g));
            }
            last.push((g, sign(g)));
        }
        let n = events.len();
        Ok(Self {
            events,
            last,
            counts: vec![0; n],
            records: vec![EventRecord::default(); n],
            roots: Vec::new(),
            samples,
            direction,
        })
    }

    pub fn is_empty(&self) -> bool {
        self.events.is_empty()
    }

    /// Scans one accepted step for roots and records them in time order.
    pub fn scan(&mut self, seg: &Segment<N>, y_new: &SVector<f64, N>) -> Scan<N> {
        if self.events.is_empty() {
            return Scan::Continue;
        }
        let (t_old, t_new) = (seg.t_old(), seg.t_new());
        self.roots.clear();
        for (i, ev) in self.events.iter().enumerate() {
            let (mut ta, (mut ga, mut sa)) = (t_old, self.last[i]);
            for j in 1..=self.samples {
                let (tb, yb) = if j == self.samples {
                    (t_new, *y_new)
                } else {
                    let tb = t_old + (t_new - t_old) * (j as f64 / self.samples as f64);
                    (tb, seg.eval(tb))
                };
                let gb = ev.value(tb, &yb);
                if !gb.is_finite() {
                    return Scan::Failed(failed(i, tb, gb));
                }
                let sb = sign(gb);
                if sa != 0 && sb != sa {
                    let rising = sa < 0;
                    let wanted = match ev.direction {
                        Direction::Either => true,
                        Direction::Rising => rising,
                        Direction::Falling => !rising,
                    };
                    if wanted {
                        let t = if sb == 0 {
                            tb
                        } else {
                            find_root(|t| ev.value(t, &seg.eval(t)), ta, ga, tb, gb)
                        };
                        self.roots.push(Root { t, event: i });
                    }
                }
                (ta, ga, sa) = (tb, gb, sb);
            }
            self.last[i] = (ga, sa);
        }
        let d = self.direction;
        self.roots
            .sort_by(|a, b| (a.t * d).partial_cmp(&(b.t * d)).expect("roots are finite"));
        for k in 0..self.roots.len() {
            let Root { t, event } = self.roots[k];
            let y = if t == t_new { *y_new } else { seg.eval(t) };
            self.records[event].t.push(t);
            self.records[event].y.push(y);
            self.counts[event] += 1;
            if self.events[event].terminal == Some(self.counts[event]) {
                return Scan::Terminal(t, y);
            }
        }
        Scan::Continue
    }
}

/// A root of `f` between `a` and `b`, where `fa` and `fb` are non-zero and of
/// opposite signs, narrowed until the bracket is 4 ulp wide: Illinois
/// regula falsi, with a bisection whenever the bracket fails to halve.
pub(crate) fn find_root(f: impl Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> f64 {
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    let mut side = 0i8;
    let mut width = (b - a).abs();
    for _ in 0..200 {
        let tol = 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        if (b - a).abs() <= tol {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        if !(c > lo && c < hi) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if !fc.is_finite() {
            // Nothing better to go on: keep the bracket's midpoint.
            return 0.5 * (a + b);
        }
        if (fc > 0.0) == (fb > 0.0) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        let new_width = (b - a).abs();
        if new_width > 0.5 * width {
            // Slow progress: bisect once.
            let m = 0.5 * (a + b);
            let fm = f(m);
            if fm == 0.0 || !fm.is_finite() {
                return m;
            }
            if (fm > 0.0) == (fb > 0.0) {
                b = m;
                fb = fm;
            } else {
                a = m;
                fa = fm;
            }
            side = 0;
        }
        width = (b - a).abs();
    }
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_of_cosine_to_a_few_ulp() {
        let r = find_root(f64::cos, 1.0, 1.0f64.cos(), 2.0, 2.0f64.cos());
        assert!((r - std::f64::consts::FRAC_PI_2).abs() <= 4.0 * f64::EPSILON * 2.0);
        // Backward bracket.
        let r = find_root(f64::cos, 2.0, 2.0f64.cos(), 1.0, 1.0f64.cos());
        assert!((r - std::f64::consts::FRAC_PI_2).abs() <= 8.0 * f64::EPSILON);
        // A function regula falsi alone converges slowly on.
        let f = |x: f64| x.powi(9) - 1e-9;
        let r = find_root(f, 0.0, f(0.0), 1.0, f(1.0));
        assert!((r - 0.1).abs() <= 1e-15, "{r}");
    }
}
