/* The deterministic inputs of gap9-mcl: a 2 m x 2 m room at 0.05 m per cell (40 x 40 cells)
 * with an inner wall and a box, 1024 particles around a known start pose, 4 updates of one
 * odometry increment each and the same 16 beams (8 per sensor, front and rear) each update.
 * tests/gap9_mcl.rs builds the very same inputs in Rust (keep the two in step): only integer
 * arithmetic and float literals here, so the C compiler cannot round anything differently. */
#ifndef GAP9_MCL_SCENARIO_H
#define GAP9_MCL_SCENARIO_H

#include <stdint.h>
#include "mclsim_kernels.h"

#define MAP_W 40
#define MAP_H 40
#define MAP_CELLS (MAP_W * MAP_H)
#define MAP_RESOLUTION 0.05f
#define MAP_ORIGIN_X 0.0f
#define MAP_ORIGIN_Y 0.0f
#define R_MAX 1.5f      /* distance map truncation, m (the paper's) */
#define SIGMA_OBS 2.0f  /* beam end-point model, m (the paper's) */
#define SIGMA_ODOM 0.1f /* odometry noise, m and rad (the paper's) */
#define ROBUST_SIGMA 0.35f /* the robust model's sigma, m (run once on the final set) */

#define N_PARTICLES 1024
#define UPDATES 4
#define SEED 42u /* initial set: key (SEED, 0); update u = 1..UPDATES: key (SEED, u) */

#define INIT_X 1.0f
#define INIT_Y 1.0f
#define INIT_YAW 0.0f
#define INIT_SIGMA_XY 0.2f
#define INIT_SIGMA_YAW 0.2f

#define INC_FORWARD 0.05f
#define INC_LATERAL 0.0f
#define INC_ROTATION 0.02f

#define N_BEAMS 16

/* Beam end points in the drone frame, metres: front sensor, then rear. */
static const MclBeam scenario_beams[N_BEAMS] = {
    {0.62f, -0.21f}, {0.65f, -0.15f}, {0.67f, -0.09f}, {0.68f, -0.03f},
    {0.68f, 0.03f},  {0.67f, 0.09f},  {0.65f, 0.15f},  {0.62f, 0.21f},
    {-0.55f, 0.19f}, {-0.58f, 0.13f}, {-0.60f, 0.08f}, {-0.61f, 0.03f},
    {-0.61f, -0.03f}, {-0.60f, -0.08f}, {-0.58f, -0.13f}, {-0.55f, -0.19f},
};

/* Occupancy (0 free, 1 occupied) of cell (i, j), row-major j * MAP_W + i: the outer walls, a
 * wall at column 26 from row 5 to row 19, a box of columns 10..13 and rows 24..29. */
static inline uint8_t scenario_cell(int i, int j)
{
    if (i == 0 || j == 0 || i == MAP_W - 1 || j == MAP_H - 1)
        return 1;
    if (i == 26 && j >= 5 && j < 20)
        return 1;
    if (i >= 10 && i < 14 && j >= 24 && j < 30)
        return 1;
    return 0;
}

/* FNV-1a, 32 bits, over n bytes: the checksum of the final particle set. */
static inline uint32_t scenario_fnv1a(const void *data, uint32_t n)
{
    const uint8_t *p = (const uint8_t *)data;
    uint32_t h = 2166136261u;
    for (uint32_t k = 0; k < n; k++) {
        h ^= p[k];
        h *= 16777619u;
    }
    return h;
}

#endif
