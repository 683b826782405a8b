/* W1 RK45 written by hand in C: the peer of hydrobody's Dormand-Prince in
 * benches/compare.py.
 *
 * V1 from (0, 0, 0, 2, 0, 0) over [0, 600] s at rtol = atol = 1e-8 with the
 * state at every second, by Dormand-Prince 5(4) with the step control of
 * Hairer's DOPRI5, rule for rule as hydrobody's (HINIT's first step, the PI
 * controller err^(0.2 - 0.75 beta) / err_old^beta with beta = 0.04, safety
 * 0.9, step ratio within [0.2, 10], no growth right after a rejection, the
 * last step stretched to the end when t + 1.01 h passes it), so that it
 * takes the same steps: compare.py checks that it makes as many right-hand
 * side evaluations as hydrobody and ends where hydrobody ends. The outputs
 * come from DOPRI5's dense output (CONTD5), formed only in steps that hold
 * an output time. What it leaves out is what a bare C loop does without:
 * stiffness detection, event functions, the checks of a non-finite state.
 *
 * Built by compare.py with
 *     cc -O3 -march=native -shared -fPIC w1_dopri.c -lm
 * Every number the right-hand side needs is an argument (compare.py passes
 * V1's), so nothing about the workload is folded in at compile time.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct v1 {
    double m[9];    /* the mass matrix M = M_RB + M_A, row-major */
    double minv[9]; /* M^-1 */
    double d[9];    /* linear damping */
    double du;      /* quadratic surge damping: X = -du |u| u */
    double tau[3];  /* the constant force and moment */
};

/* V1's right-hand side, M nudot + C(nu) nu = tau, at y = (x, y, phi, u, v, r). */
static void rhs(const struct v1 *p, const double *y, double *f) {
    double phi = y[2], u = y[3], v = y[4], r = y[5];
    double s = sin(phi), c = cos(phi);
    double px = p->m[0] * u + p->m[1] * v + p->m[2] * r;
    double py = p->m[3] * u + p->m[4] * v + p->m[5] * r;
    double fx =
        p->tau[0] - (p->d[0] * u + p->d[1] * v + p->d[2] * r) - p->du * fabs(u) * u + r * py;
    double fy = p->tau[1] - (p->d[3] * u + p->d[4] * v + p->d[5] * r) - r * px;
    double fn = p->tau[2] - (p->d[6] * u + p->d[7] * v + p->d[8] * r) - (u * py - v * px);
    f[0] = u * c - v * s;
    f[1] = u * s + v * c;
    f[2] = r;
    f[3] = p->minv[0] * fx + p->minv[1] * fy + p->minv[2] * fn;
    f[4] = p->minv[3] * fx + p->minv[4] * fy + p->minv[5] * fn;
    f[5] = p->minv[6] * fx + p->minv[7] * fy + p->minv[8] * fn;
}

/* Dormand-Prince 5(4): the stages, the error weights, the dense output. */
static const double A21 = 1.0 / 5.0;
static const double A31 = 3.0 / 40.0, A32 = 9.0 / 40.0;
static const double A41 = 44.0 / 45.0, A42 = -56.0 / 15.0, A43 = 32.0 / 9.0;
static const double A51 = 19372.0 / 6561.0, A52 = -25360.0 / 2187.0, A53 = 64448.0 / 6561.0,
                    A54 = -212.0 / 729.0;
static const double A61 = 9017.0 / 3168.0, A62 = -355.0 / 33.0, A63 = 46732.0 / 5247.0,
                    A64 = 49.0 / 176.0, A65 = -5103.0 / 18656.0;
static const double A71 = 35.0 / 384.0, A73 = 500.0 / 1113.0, A74 = 125.0 / 192.0,
                    A75 = -2187.0 / 6784.0, A76 = 11.0 / 84.0;
static const double E1 = 71.0 / 57600.0, E3 = -71.0 / 16695.0, E4 = 71.0 / 1920.0,
                    E5 = -17253.0 / 339200.0, E6 = 22.0 / 525.0, E7 = -1.0 / 40.0;
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;

#define N 6
#define FOR for (int j = 0; j < N; ++j)

/* HINIT of DOPRI5 (Hairer, Norsett, Wanner, Solving ODEs I, II.4). */
static double initial_step(const struct v1 *p, const double *y, const double *f0, double rtol,
                           double atol, double h_max) {
    double sk[N], dnf = 0.0, dny = 0.0, y1[N], f1[N], der2 = 0.0;
    FOR {
        sk[j] = atol + rtol * fabs(y[j]);
        dnf += (f0[j] / sk[j]) * (f0[j] / sk[j]);
        dny += (y[j] / sk[j]) * (y[j] / sk[j]);
    }
    double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : sqrt(dny / dnf) * 0.01;
    h = fmin(h, h_max);
    FOR y1[j] = y[j] + h * f0[j];
    rhs(p, y1, f1);
    FOR der2 += ((f1[j] - f0[j]) / sk[j]) * ((f1[j] - f0[j]) / sk[j]);
    der2 = sqrt(der2) / h;
    double der12 = fmax(fabs(der2), sqrt(dnf));
    double h1 = der12 <= 1e-15 ? fmax(1e-6, fabs(h) * 1e-3) : pow(0.01 / der12, 0.2);
    return fmin(fmin(100.0 * fabs(h), h1), h_max);
}

/* One run from y0 over [t0, t1] with the states at the n_eval times t_eval
 * (increasing, within the span) written to out (n_eval x 6); returns the
 * number of right-hand side evaluations. */
static long dopri(const struct v1 *p, const double *y0, double t0, double t1,
                  const double *t_eval, long n_eval, double rtol, double atol, double *out) {
    const double beta = 0.04, expo1 = 0.2 - 0.75 * beta, safety = 0.9;
    double y[N], y1[N], ys[N], k1[N], k2[N], k3[N], k4[N], k5[N], k6[N], k7[N];
    double h_max = t1 - t0, t = t0, fac_old_beta = pow(1e-4, beta);
    int reject = 0;
    long i_out = 0, nfev = 2;
    memcpy(y, y0, sizeof y);
    rhs(p, y, k1);
    double h = initial_step(p, y, k1, rtol, atol, h_max);
    while (i_out < n_eval && t_eval[i_out] <= t0) {
        memcpy(out + N * i_out, y0, sizeof y);
        ++i_out;
    }
    for (;;) {
        int last = 0;
        double t_new = t + h;
        if (t + 1.01 * h > t1) {
            h = t1 - t;
            t_new = t1;
            last = 1;
        }
        FOR ys[j] = y[j] + h * (A21 * k1[j]);
        rhs(p, ys, k2);
        FOR ys[j] = y[j] + h * (A31 * k1[j] + A32 * k2[j]);
        rhs(p, ys, k3);
        FOR ys[j] = y[j] + h * (A41 * k1[j] + A42 * k2[j] + A43 * k3[j]);
        rhs(p, ys, k4);
        FOR ys[j] = y[j] + h * (A51 * k1[j] + A52 * k2[j] + A53 * k3[j] + A54 * k4[j]);
        rhs(p, ys, k5);
        FOR ys[j] = y[j] + h * (A61 * k1[j] + A62 * k2[j] + A63 * k3[j] + A64 * k4[j] + A65 * k5[j]);
        rhs(p, ys, k6);
        FOR y1[j] = y[j] + h * (A71 * k1[j] + A73 * k3[j] + A74 * k4[j] + A75 * k5[j] + A76 * k6[j]);
        rhs(p, y1, k7);
        nfev += 6;
        double err = 0.0;
        FOR {
            double e = h * (E1 * k1[j] + E3 * k3[j] + E4 * k4[j] + E5 * k5[j] + E6 * k6[j] +
                            E7 * k7[j]);
            double sk = atol + rtol * fmax(fabs(y[j]), fabs(y1[j]));
            err += (e / sk) * (e / sk);
        }
        err = sqrt(err / N);
        double fac11 = pow(err, expo1);
        if (err <= 1.0) {
            double fac = fmin(5.0, fmax(0.1, fac11 / fac_old_beta / safety));
            double h_new = fmin(h / fac, h_max);
            fac_old_beta = pow(fmax(err, 1e-4), beta);
            if (reject)
                h_new = fmin(h_new, h);
            reject = 0;
            if (i_out < n_eval && t_eval[i_out] <= t_new) {
                /* CONTD5: y(t + th h) from the step's five coefficients. */
                double r1[N], r2[N], r3[N], r4[N];
                FOR {
                    r1[j] = y1[j] - y[j];
                    r2[j] = h * k1[j] - r1[j];
                    r3[j] = r1[j] - h * k7[j] - r2[j];
                    r4[j] = h * (D1 * k1[j] + D3 * k3[j] + D4 * k4[j] + D5 * k5[j] +
                                 D6 * k6[j] + D7 * k7[j]);
                }
                while (i_out < n_eval && t_eval[i_out] <= t_new) {
                    double te = t_eval[i_out], *o = out + N * i_out;
                    if (te == t_new) {
                        memcpy(o, y1, sizeof y1);
                    } else {
                        double th = (te - t) / h, th1 = 1.0 - th;
                        FOR o[j] = y[j] + (r1[j] + (r2[j] + (r3[j] + r4[j] * th1) * th) * th1) * th;
                    }
                    ++i_out;
                }
            }
            memcpy(y, y1, sizeof y);
            memcpy(k1, k7, sizeof k1);
            t = t_new;
            if (last)
                break;
            h = h_new;
        } else {
            h = h / fmin(5.0, fac11 / safety);
            reject = 1;
        }
    }
    return nfev;
}

static struct v1 params(const double *m, const double *minv, const double *d, double du,
                        const double *tau) {
    struct v1 p;
    memcpy(p.m, m, sizeof p.m);
    memcpy(p.minv, minv, sizeof p.minv);
    memcpy(p.d, d, sizeof p.d);
    memcpy(p.tau, tau, sizeof p.tau);
    p.du = du;
    return p;
}

/* One run (see dopri); returns its right-hand side evaluations. */
long w1_dopri(const double *y0, double t0, double t1, const double *t_eval, long n_eval,
              double rtol, double atol, const double *m, const double *minv, const double *d,
              double du, const double *tau, double *out) {
    struct v1 p = params(m, minv, d, du, tau);
    return dopri(&p, y0, t0, t1, t_eval, n_eval, rtol, atol, out);
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median wall time (s) of `repeats` (1..=1000) runs, each timed alone in
 * C as hydrobody's kernel is timed in Rust: no Python in the loop. */
double w1_dopri_median_seconds(long repeats, const double *y0, double t0, double t1,
                               const double *t_eval, long n_eval, double rtol, double atol,
                               const double *m, const double *minv, const double *d, double du,
                               const double *tau, double *out) {
    double times[1000];
    struct v1 p = params(m, minv, d, du, tau);
    if (repeats < 1)
        repeats = 1;
    if (repeats > 1000)
        repeats = 1000;
    for (long i = 0; i < repeats; ++i) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        dopri(&p, y0, t0, t1, t_eval, n_eval, rtol, atol, out);
        __asm__ volatile("" : : "r"(out) : "memory");
        clock_gettime(CLOCK_MONOTONIC, &b);
        times[i] = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
    }
    qsort(times, (size_t)repeats, sizeof times[0], by_value);
    return times[repeats / 2];
}
