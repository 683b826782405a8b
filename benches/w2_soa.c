/* W2 written by hand the way a vectorising C programmer would write it: the
 * hand-vectorised peer of hydrobody's batch in benches/compare.py.
 *
 * V1 trajectories by RK4, final states only. Structure of arrays: a chunk of
 * CHUNK trajectories at a time, its states transposed into CHUNK-long rows
 * that stay in L1; each RK4 step is one `omp simd` loop over the chunk's
 * lanes, so the compiler turns it into vector instructions as wide as the
 * processor's (-march=native) and the out-of-order core overlaps independent
 * lanes' chains. sin and cos come from glibc's vector math library (libmvec),
 * which GCC calls for `omp simd` loops under -ffast-math. Chunks are shared
 * among OpenMP threads.
 *
 * Built by compare.py with
 *     cc -O3 -march=native -mprefer-vector-width=512 -ffast-math
 *        -fno-builtin-sin -fno-builtin-cos -fopenmp -shared -fPIC w2_soa.c -lmvec -lm
 * (without -fno-builtin-sin/cos GCC fuses the pair into one scalar sincos
 * call, which it cannot vectorise).
 * Every number the right-hand side needs is an argument (compare.py passes
 * V1's), so nothing about the workload is folded in at compile time.
 *
 * With -DW2_MAIN it is a program of its own, the C twin of
 * `cargo run --release --example w2 -- THREADS RUNS` (the same spread,
 * reference::w2_spread; the same two lines printed), for timing the two in
 * turn without Python:
 *     cc -DW2_MAIN <the flags above but -shared -fPIC> w2_soa.c -o w2_soa -lmvec -lm
 *     ./w2_soa THREADS RUNS
 */
#include <math.h>
#include <string.h>

#define CHUNK 64

struct v1 {
    double m[9];    /* the mass matrix M = M_RB + M_A, row-major */
    double minv[9]; /* M^-1 */
    double d[9];    /* linear damping */
    double du;      /* quadratic surge damping: X = -du |u| u */
    double ty;      /* the constant sway force */
};

struct dy {
    double x, y, phi, u, v, r;
};

/* V1's right-hand side, M nudot + C(nu) nu = tau, at (phi, u, v, r). */
static inline struct dy rhs(const struct v1 *p, double tx, double tn, double phi, double u,
                            double v, double r) {
    double s = sin(phi), c = cos(phi);
    double px = p->m[0] * u + p->m[1] * v + p->m[2] * r;
    double py = p->m[3] * u + p->m[4] * v + p->m[5] * r;
    double fx = tx - (p->d[0] * u + p->d[1] * v + p->d[2] * r) - p->du * fabs(u) * u + r * py;
    double fy = p->ty - (p->d[3] * u + p->d[4] * v + p->d[5] * r) - r * px;
    double fn = tn - (p->d[6] * u + p->d[7] * v + p->d[8] * r) - (u * py - v * px);
    struct dy k = {
        u * c - v * s,
        u * s + v * c,
        r,
        p->minv[0] * fx + p->minv[1] * fy + p->minv[2] * fn,
        p->minv[3] * fx + p->minv[4] * fy + p->minv[5] * fn,
        p->minv[6] * fx + p->minv[7] * fy + p->minv[8] * fn,
    };
    return k;
}

/* y + a k, for the stage's arguments. */
#define STAGE(a, k) y2 + (a) * (k).phi, y3 + (a) * (k).u, y4 + (a) * (k).v, y5 + (a) * (k).r

/* n trajectories from y0 (n x 6, row-major) with surge force tx[i] and yaw
 * moment tn[i], `steps` RK4 steps of dt each, on `threads` OpenMP threads;
 * the final states go to out (n x 6). */
void w2_rk4(long n, const double *y0, const double *tx, const double *tn, const double *m,
            const double *minv, const double *d, double du, double ty, long steps, double dt,
            int threads, double *out) {
    struct v1 p;
    memcpy(p.m, m, sizeof p.m);
    memcpy(p.minv, minv, sizeof p.minv);
    memcpy(p.d, d, sizeof p.d);
    p.du = du;
    p.ty = ty;
    const double h2 = 0.5 * dt, h6 = dt / 6.0;
    long chunks = (n + CHUNK - 1) / CHUNK;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long ch = 0; ch < chunks; ++ch) {
        double Y0[CHUNK], Y1[CHUNK], Y2[CHUNK], Y3[CHUNK], Y4[CHUNK], Y5[CHUNK];
        double X[CHUNK], N[CHUNK];
        long first = ch * CHUNK;
        for (int i = 0; i < CHUNK; ++i) {
            long k = first + i < n ? first + i : n - 1; /* pad with the last */
            Y0[i] = y0[6 * k];
            Y1[i] = y0[6 * k + 1];
            Y2[i] = y0[6 * k + 2];
            Y3[i] = y0[6 * k + 3];
            Y4[i] = y0[6 * k + 4];
            Y5[i] = y0[6 * k + 5];
            X[i] = tx[k];
            N[i] = tn[k];
        }
        for (long step = 0; step < steps; ++step) {
#pragma omp simd
            for (int i = 0; i < CHUNK; ++i) {
                double y2 = Y2[i], y3 = Y3[i], y4 = Y4[i], y5 = Y5[i];
                struct dy k1 = rhs(&p, X[i], N[i], y2, y3, y4, y5);
                struct dy k2 = rhs(&p, X[i], N[i], STAGE(h2, k1));
                struct dy k3 = rhs(&p, X[i], N[i], STAGE(h2, k2));
                struct dy k4 = rhs(&p, X[i], N[i], STAGE(dt, k3));
#define SUM(f) (k1.f + 2.0 * k2.f + 2.0 * k3.f + k4.f)
                Y0[i] += h6 * SUM(x);
                Y1[i] += h6 * SUM(y);
                Y2[i] = y2 + h6 * SUM(phi);
                Y3[i] = y3 + h6 * SUM(u);
                Y4[i] = y4 + h6 * SUM(v);
                Y5[i] = y5 + h6 * SUM(r);
            }
        }
        for (int i = 0; i < CHUNK && first + i < n; ++i) {
            out[6 * (first + i)] = Y0[i];
            out[6 * (first + i) + 1] = Y1[i];
            out[6 * (first + i) + 2] = Y2[i];
            out[6 * (first + i) + 3] = Y3[i];
            out[6 * (first + i) + 4] = Y4[i];
            out[6 * (first + i) + 5] = Y5[i];
        }
    }
}

#ifdef W2_MAIN
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

/* frac(0.5 + a i), the low-discrepancy sequence of reference::w2_spread. */
static double frac(long i, double a) {
    double x = 0.5 + a * (double)i;
    return x - floor(x);
}

static double seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* V1 (hydrobody::reference::v1, as compare.py writes it out) and W2's shape:
 * 10,000 trajectories over 100 s at dt = 0.05 s; prints the mean final
 * surge and the best of RUNS wall-clock times on THREADS threads. */
int main(int argc, char **argv) {
    int threads = argc > 1 ? atoi(argv[1]) : 1, runs = argc > 2 ? atoi(argv[2]) : 3;
    const long n = 10000;
    const double M = 6.0e6, XG = 1.5, YG = 0.2, JG = 2.166e9;
    const double M11 = 3.0e5, M22 = 4.8e6, M23 = 9.12e6, M33 = 1.386e9;
    const double JA = JG + M * (XG * XG + YG * YG);
    double m[9] = {M + M11, 0.0, -M * YG, 0.0, M + M22, M * XG + M23, -M * YG, M * XG + M23, JA + M33};
    double d[9] = {6.3e4, 0.0, 0.0, 0.0, 5.4e5, 1.0e6, 0.0, 1.0e6, 1.78e8};
    /* The inverse of the symmetric M by its cofactors. */
    double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8];
    double c02 = m[3] * m[7] - m[4] * m[6], det = m[0] * c00 + m[1] * c01 + m[2] * c02;
    double minv[9] = {
        c00 / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
        c01 / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
        c02 / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det,
    };
    double *y0 = calloc(6 * n, sizeof *y0), *tx = malloc(n * sizeof *tx);
    double *tn = malloc(n * sizeof *tn), *out = malloc(6 * n * sizeof *out);
    if (!y0 || !tx || !tn || !out) return 1;
    for (long i = 0; i < n; ++i) {
        tx[i] = 1e5 + 4e5 * frac(i, 0.754877666246693);
        tn[i] = -5e6 + 1e7 * frac(i, 0.569840290998053);
        y0[6 * i + 3] = 3.0 * frac(i, 0.430159709001947);
    }
    double best = INFINITY;
    for (int r = 0; r < (runs > 0 ? runs : 1); ++r) {
        double start = seconds();
        w2_rk4(n, y0, tx, tn, m, minv, d, 2.0e4, 2.0e4, 2000, 0.05, threads, out);
        double took = seconds() - start;
        best = took < best ? took : best;
    }
    double mean_u = 0.0;
    for (long i = 0; i < n; ++i) mean_u += out[6 * i + 3];
    printf("W2 shape (C), %d thread(s): mean final surge %.6f m/s\n", threads, mean_u / (double)n);
    printf("best of %d runs: %.1f ms (%.1f ns a step)\n", runs, 1e3 * best, best / 2e7 * 1e9);
    return 0;
}
#endif
