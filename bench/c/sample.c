/*
 * W1 in C: the same uniform sampling loop as the library's sampleUniform (src/spline-data.ts), on the same power
 * coefficients, so the bench can compare JavaScript with `cc -O3`. Compiled at bench time; skipped if cc is missing.
 *
 * usage: sample <input.bin> <output.bin> [soa]
 * input: int32 dimension(=2), int32 segments, int32 count, int32 rounds, then (segments+1) knots and
 *        segments*2*4 coefficients (c0..c3 per segment and axis), then the end point (2 doubles; the last sample
 *        is the end point itself, as in the library), little-endian doubles.
 * output: count*2 doubles (the points of the last round): x0 y0 x1 y1 … interleaved, or with `soa` (structure of
 *         arrays: the loop writes two arrays xs and ys) all x then all y. stdout: the median nanoseconds of one full
 *         sampling.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int compare(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void sample(const double *knots, const double *c, const double *endp, int segments, int count, double *out) {
  const int last = segments;
  const double u0 = knots[0], uN = knots[last];
  const double step = (uN - u0) / (count - 1);
  int s = 0;
  double start = u0, end = knots[1], h = end - start;
  for (int j = 0; j < count; j++) {
    const double u = j == count - 1 ? uN : u0 + j * step;
    while (u >= end && s < last - 1) {
      s++;
      start = end;
      end = knots[s + 1];
      h = end - start;
    }
    const double t = (u - start) / h;
    const double *k = c + s * 8;
    out[2 * j] = k[0] + t * (k[1] + t * (k[2] + t * k[3]));
    out[2 * j + 1] = k[4] + t * (k[5] + t * (k[6] + t * k[7]));
  }
  out[2 * (count - 1)] = endp[0];
  out[2 * (count - 1) + 1] = endp[1];
}

/* The same loop writing two arrays (structure of arrays): xs[j], ys[j]. */
static void sample_soa(const double *knots, const double *c, const double *endp, int segments, int count, double *xs,
                       double *ys) {
  const int last = segments;
  const double u0 = knots[0], uN = knots[last];
  const double step = (uN - u0) / (count - 1);
  int s = 0;
  double start = u0, end = knots[1], h = end - start;
  for (int j = 0; j < count; j++) {
    const double u = j == count - 1 ? uN : u0 + j * step;
    while (u >= end && s < last - 1) {
      s++;
      start = end;
      end = knots[s + 1];
      h = end - start;
    }
    const double t = (u - start) / h;
    const double *k = c + s * 8;
    xs[j] = k[0] + t * (k[1] + t * (k[2] + t * k[3]));
    ys[j] = k[4] + t * (k[5] + t * (k[6] + t * k[7]));
  }
  xs[count - 1] = endp[0];
  ys[count - 1] = endp[1];
}

static void run(int soa, const double *knots, const double *c, const double *endp, int segments, int count,
                double *out) {
  if (soa)
    sample_soa(knots, c, endp, segments, count, out, out + count);
  else
    sample(knots, c, endp, segments, count, out);
}

int main(int argc, char **argv) {
  if (argc != 3 && argc != 4) return 2;
  const int soa = argc == 4 && argv[3][0] == 's';
  FILE *f = fopen(argv[1], "rb");
  if (!f) return 3;
  int32_t header[4];
  if (fread(header, sizeof header, 1, f) != 1) return 4;
  const int segments = header[1], count = header[2], rounds = header[3];
  double *knots = malloc(sizeof(double) * (segments + 1));
  double *c = malloc(sizeof(double) * segments * 8);
  double *out = malloc(sizeof(double) * count * 2);
  double *times = malloc(sizeof(double) * rounds);
  if (fread(knots, sizeof(double), segments + 1, f) != (size_t)(segments + 1)) return 5;
  if (fread(c, sizeof(double), segments * 8, f) != (size_t)(segments * 8)) return 6;
  double endp[2];
  if (fread(endp, sizeof(double), 2, f) != 2) return 8;
  fclose(f);
  /* Warm-up, then rounds; each round repeats the sampling until 50 ms have passed and keeps the mean. */
  for (int w = 0; w < 3; w++) run(soa, knots, c, endp, segments, count, out);
  for (int r = 0; r < rounds; r++) {
    double total = 0;
    int reps = 0;
    do {
      const double t0 = now_ns();
      run(soa, knots, c, endp, segments, count, out);
      total += now_ns() - t0;
      reps++;
    } while (total < 5e7 && rounds > 1);
    times[r] = total / reps;
  }
  qsort(times, rounds, sizeof(double), compare);
  const double median = rounds % 2 ? times[rounds / 2] : 0.5 * (times[rounds / 2 - 1] + times[rounds / 2]);
  FILE *o = fopen(argv[2], "wb");
  if (!o) return 7;
  fwrite(out, sizeof(double), count * 2, o);
  fclose(o);
  printf("%.1f\n", median);
  return 0;
}
