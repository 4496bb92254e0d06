/* gap9-mcl: Monte Carlo Localization on the GAP9 cluster through the C ABI of mclsim's
 * kernels (capi/include/mclsim_kernels.h and mclsim_robust.h, libmclsim_kernels_capi.a), in the
 * GAP SDK's style.
 *
 * main() opens the cluster and sends it one task; the task forks one team of all the workers
 * per update, and every worker k of n runs the four steps on its share, with a team barrier
 * between phases and worker 0 doing the serial parts (as firmware/src/step.rs and
 * kernels::driver do):
 *
 *   motion        mcl_motion_V on mcl_core_particles(N, k, n)
 *   observation   mcl_observation_V on the same particles
 *   resampling    mcl_resampling_block_sums_V on mcl_core_blocks(NB, k, n);
 *                 worker 0: mcl_resampling_plan;
 *                 mcl_resampling_draw_by_destination_V on mcl_core_share(N, k, n)
 *   pose          mcl_pose_block_sums_V of the (weighted) front set on the worker's blocks;
 *                 worker 0: mcl_pose_combine
 *
 * and the cluster controller swaps the front and back sets between updates. Worker 0 reads its
 * cycle counter (pi_perf_*) after each phase's closing barrier, so each step's time is the
 * team's (the slowest worker's, barrier included). After the timed updates, one more fork
 * weighs the final set once with the robust observation model: every worker fills its share
 * of the table (mcl_robust_table_fill_M on mcl_core_share(MCL_ROBUST_TABLE_LEN_M, k, n)), a
 * barrier, its share of the cost map (mcl_robust_cost_map_fill_M on mcl_core_share(MAP_CELLS
 * + 1, k, n): the table's entry for every distance cell), a barrier, then
 * mcl_observation_robust_V on its particles. Printed: the pose estimate of each update and the
 * plan (as float bits), the FNV-1a checksum of the final set, the FNV-1a of the robust table,
 * of its cost map and of the set it weighed, and the ns per particle at 400 MHz per step of the
 * updates (Table I of the paper). tests/gap9_mcl.rs checks the bits against kernels::driver
 * and kernels::robust run natively on the same inputs (scenario.h).
 *
 * The precision variant is chosen at compile time: -DVARIANT_fp32 (the default), -DVARIANT_fp32qm
 * or -DVARIANT_fp16qm (`make VARIANT=fp16qm`); the names below with _V are that variant's. */
#include <stdint.h>
#include <string.h>

#include "pmsis.h"
#include "mclsim_kernels.h"
#include "mclsim_robust.h"
#include "scenario.h"

/* The variant's types and functions. */
#if defined(VARIANT_fp16qm)
#define VARIANT_NAME "fp16qm"
#define V(name) name##_fp16qm
typedef MclParticlesF16 particles_t;
typedef MclRecordF16 record_t;
typedef MclMapU8 map_t;
typedef uint8_t cell_t;
#define DISTANCE_TRANSFORM mcl_distance_transform_u8
#define OBSERVATION_MODEL mcl_observation_model_u8
#define ROBUST_TABLE_SPEC mcl_robust_table_spec_u8
#define ROBUST_TABLE_FILL mcl_robust_table_fill_u8
#define ROBUST_COST_MAP_FILL mcl_robust_cost_map_fill_u8
#define ROBUST_TABLE_LEN MCL_ROBUST_TABLE_LEN_U8
#elif defined(VARIANT_fp32qm)
#define VARIANT_NAME "fp32qm"
#define V(name) name##_fp32qm
typedef MclParticlesF32 particles_t;
typedef MclRecordF32 record_t;
typedef MclMapU8 map_t;
typedef uint8_t cell_t;
#define DISTANCE_TRANSFORM mcl_distance_transform_u8
#define OBSERVATION_MODEL mcl_observation_model_u8
#define ROBUST_TABLE_SPEC mcl_robust_table_spec_u8
#define ROBUST_TABLE_FILL mcl_robust_table_fill_u8
#define ROBUST_COST_MAP_FILL mcl_robust_cost_map_fill_u8
#define ROBUST_TABLE_LEN MCL_ROBUST_TABLE_LEN_U8
#else
#define VARIANT_NAME "fp32"
#define V(name) name##_fp32
typedef MclParticlesF32 particles_t;
typedef MclRecordF32 record_t;
typedef MclMapF32 map_t;
typedef float cell_t;
#define DISTANCE_TRANSFORM mcl_distance_transform_fp32
#define OBSERVATION_MODEL mcl_observation_model_fp32
#define ROBUST_TABLE_SPEC mcl_robust_table_spec_fp32
#define ROBUST_TABLE_FILL mcl_robust_table_fill_fp32
#define ROBUST_COST_MAP_FILL mcl_robust_cost_map_fill_fp32
#define ROBUST_TABLE_LEN MCL_ROBUST_TABLE_LEN_F32
#endif

#define N N_PARTICLES
#define NB ((N + MCL_BLOCK - 1) / MCL_BLOCK)
#define MAX_CORES 8

#ifdef __MCLSIM__
/* mclsim's region markers, the same ids as its firmware's (mailbox::regions). */
#define REGION_BEGIN(id) mclsim_region_begin(id)
#define REGION_END(id) mclsim_region_end(id)
#else
#define REGION_BEGIN(id) ((void)0)
#define REGION_END(id) ((void)0)
#endif
enum { REG_OBSERVATION = 1, REG_MOTION = 2, REG_RESAMPLING = 3, REG_POSE = 4 };

/* The particles, the distance map and the per-block sums in L1 (the paper's placement for up
 * to 1,024 particles); the occupancy grid and the transform's scratch in L2. */
PI_L1 static record_t set_a[N], set_b[N];
PI_L1 static cell_t distance[MAP_CELLS + 1];
PI_L1 static float prefix[NB + 1];
PI_L1 static MclPoseSums pose_sums[NB];
PI_L1 static MclGridBeam grid_beams[N_BEAMS];
PI_L1 static uint8_t robust_table[ROBUST_TABLE_LEN];
PI_L1 static uint8_t robust_costs[MAP_CELLS + 1];
PI_L2 static uint8_t grid[MAP_CELLS];
PI_L2 static uint32_t edt_scratch[MAP_CELLS + 3 * MAP_W];

enum { T_START, T_MOTION, T_OBSERVATION, T_RESAMPLING, T_POSE, T_COUNT };
static const char *const step_names[4] = {"motion", "observation", "resampling", "pose"};

/* One update, shared by the team: in L1, as the firmware keeps its task (in L2 every worker
 * would wait for L2 on each read of it). */
struct update {
    particles_t front, back;
    map_t map;
    MclObservationModel model;
    MclRobustTableSpec robust_spec;
    MclRobustTableModel robust_model;
    MclRobustCostMap robust_costs;
    MclOdomIncrement inc;
    MclMotionNoise noise;
    MclRngKey key;
    MclPlan plan;
    MclPose pose;
    int32_t has_pose;
    uint32_t t[T_COUNT];
    int32_t status[MAX_CORES];
};
PI_L1 static struct update upd;

static void update_worker(void *arg)
{
    struct update *u = (struct update *)arg;
    uint32_t k = pi_core_id(), n = pi_cl_team_nb_cores();
    MclRange mine = mcl_core_particles(N, k, n);
    MclRange blocks = mcl_core_blocks(NB, k, n);
    MclRange slots = mcl_core_share(N, k, n);
    int32_t st = 0;

    if (k == 0) {
        pi_perf_conf(1 << PI_PERF_CYCLES);
        pi_perf_reset();
        pi_perf_start();
    }
    pi_cl_team_barrier();
    if (k == 0)
        u->t[T_START] = pi_perf_read(PI_PERF_CYCLES);

    REGION_BEGIN(REG_MOTION);
    st |= V(mcl_motion)(&u->front, mine.start, mine.end, &u->inc, &u->noise, u->key);
    pi_cl_team_barrier();
    REGION_END(REG_MOTION);
    if (k == 0)
        u->t[T_MOTION] = pi_perf_read(PI_PERF_CYCLES);

    REGION_BEGIN(REG_OBSERVATION);
    st |= V(mcl_observation)(&u->front, mine.start, mine.end, &u->map, grid_beams, N_BEAMS,
                               &u->model);
    pi_cl_team_barrier();
    REGION_END(REG_OBSERVATION);
    if (k == 0)
        u->t[T_OBSERVATION] = pi_perf_read(PI_PERF_CYCLES);

    REGION_BEGIN(REG_RESAMPLING);
    st |= V(mcl_resampling_block_sums)(&u->front, blocks.start, blocks.end, prefix, NB + 1);
    pi_cl_team_barrier();
    if (k == 0)
        st |= mcl_resampling_plan(prefix, NB + 1, N, u->key, &u->plan);
    pi_cl_team_barrier();
    st |= V(mcl_resampling_draw_by_destination)(&u->front, &u->back, &u->plan, prefix, NB + 1,
                                                  slots.start, slots.end);
    pi_cl_team_barrier();
    REGION_END(REG_RESAMPLING);
    if (k == 0)
        u->t[T_RESAMPLING] = pi_perf_read(PI_PERF_CYCLES);

    /* The draw wrote the back set only: the front set still holds the weighted particles. */
    REGION_BEGIN(REG_POSE);
    st |= V(mcl_pose_block_sums)(&u->front, blocks.start, blocks.end, pose_sums, NB);
    pi_cl_team_barrier();
    if (k == 0) {
        int32_t r = mcl_pose_combine(pose_sums, NB, &u->pose);
        u->has_pose = r == 1;
        if (r < 0)
            st |= r;
    }
    pi_cl_team_barrier();
    REGION_END(REG_POSE);
    if (k == 0)
        u->t[T_POSE] = pi_perf_read(PI_PERF_CYCLES);

    u->status[k] = st;
}

/* The robust observation of the final set, once: each worker fills its share of the table,
 * then (after a barrier: every entry is built) its share of the cost map, then (after a
 * barrier: every cell is built) weighs its particles with it. */
static void robust_worker(void *arg)
{
    struct update *u = (struct update *)arg;
    uint32_t k = pi_core_id(), n = pi_cl_team_nb_cores();
    MclRange entries = mcl_core_share(ROBUST_TABLE_LEN, k, n);
    MclRange mine = mcl_core_particles(N, k, n);
    int32_t st = ROBUST_TABLE_FILL(&u->robust_spec, entries.start, entries.end, robust_table,
                                   ROBUST_TABLE_LEN);
    pi_cl_team_barrier();
    MclRange cells = mcl_core_share(MAP_CELLS + 1, k, n);
    st |= ROBUST_COST_MAP_FILL(&u->robust_model, &u->map, cells.start, cells.end, robust_costs,
                               MAP_CELLS + 1);
    pi_cl_team_barrier();
    st |= V(mcl_observation_robust)(&u->front, mine.start, mine.end, &u->map, grid_beams,
                                      N_BEAMS, &u->robust_costs);
    u->status[k] = st;
}

static uint32_t bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

/* x tenths of a nanosecond per particle at 400 MHz (2.5 ns a cycle) for `cycles` over all
 * updates. */
static uint32_t tenth_ns_per_particle(uint64_t cycles)
{
    return (uint32_t)((cycles * 25u + (uint64_t)N * UPDATES / 2) / ((uint64_t)N * UPDATES));
}

struct run {
    uint64_t cycles[4];
    int32_t failed;
};

static void cluster_main(void *arg)
{
    struct run *run = (struct run *)arg;
    struct update *u = &upd;
    uint32_t cores = pi_cl_cluster_nb_cores();
    MclGridGeometry geometry = {MAP_W, MAP_H, MAP_RESOLUTION, MAP_ORIGIN_X, MAP_ORIGIN_Y};

    /* The inputs: distance map, observation model, beams in grid units, initial set. */
    for (int j = 0; j < MAP_H; j++)
        for (int i = 0; i < MAP_W; i++)
            grid[j * MAP_W + i] = scenario_cell(i, j);
    if (mcl_distance_transform_scratch_len(&geometry) > sizeof edt_scratch / sizeof edt_scratch[0]
        || DISTANCE_TRANSFORM(grid, &geometry, R_MAX, distance, MAP_CELLS + 1, edt_scratch,
                                       sizeof edt_scratch / sizeof edt_scratch[0]) != MCL_OK) {
        printf("gap9-mcl: distance transform failed\n");
        run->failed = 1;
        return;
    }
    u->map = (map_t){geometry, R_MAX, distance, MAP_CELLS + 1};
    u->front = (particles_t){MCL_LAYOUT_AOS, N, set_a, NULL, NULL, NULL, NULL};
    u->back = (particles_t){MCL_LAYOUT_AOS, N, set_b, NULL, NULL, NULL, NULL};
    u->inc = (MclOdomIncrement){INC_FORWARD, INC_LATERAL, INC_ROTATION};
    u->noise = (MclMotionNoise){SIGMA_ODOM, SIGMA_ODOM, SIGMA_ODOM};
    MclPose start = {INIT_X, INIT_Y, INIT_YAW};
    if (OBSERVATION_MODEL(SIGMA_OBS, &u->map, &u->model) != MCL_OK
        || mcl_to_grid_beams(scenario_beams, N_BEAMS, MAP_RESOLUTION, grid_beams) != MCL_OK
        || V(mcl_init_gaussian)(&u->front, 0, N, (MclRngKey){SEED, 0}, &start, INIT_SIGMA_XY,
                                  INIT_SIGMA_YAW) != MCL_OK) {
        printf("gap9-mcl: set-up failed\n");
        run->failed = 1;
        return;
    }
    printf("gap9-mcl: variant %s, layout aos, %d particles, %u cores, %d beams, %d updates\n",
           VARIANT_NAME, N, (unsigned)cores, N_BEAMS, UPDATES);

    for (uint32_t step = 1; step <= UPDATES; step++) {
        u->key = (MclRngKey){SEED, step};
        pi_cl_team_fork(cores, update_worker, u);
        for (uint32_t k = 0; k < cores; k++)
            if (u->status[k] != MCL_OK) {
                printf("gap9-mcl: update %u: worker %u status %d\n", (unsigned)step, (unsigned)k,
                       (int)u->status[k]);
                run->failed = 1;
            }
        for (int s = 0; s < 4; s++)
            run->cycles[s] += u->t[s + 1] - u->t[s];
        if (u->has_pose)
            printf("update %u pose %08x %08x %08x plan %08x %08x\n", (unsigned)step,
                   (unsigned)bits(u->pose.x), (unsigned)bits(u->pose.y),
                   (unsigned)bits(u->pose.yaw), (unsigned)bits(u->plan.total),
                   (unsigned)bits(u->plan.u));
        else
            printf("update %u pose none plan %08x %08x\n", (unsigned)step,
                   (unsigned)bits(u->plan.total), (unsigned)bits(u->plan.u));
        particles_t t = u->front;
        u->front = u->back;
        u->back = t;
    }
    printf("checksum %08x\n", (unsigned)scenario_fnv1a(u->front.records, N * sizeof(record_t)));
    printf("estimate x %d mm, y %d mm, yaw %d mrad\n", (int)(u->pose.x * 1000.0f),
           (int)(u->pose.y * 1000.0f), (int)(u->pose.yaw * 1000.0f));

    /* The robust model (default mixture, sigma ROBUST_SIGMA) on the final set, once. */
    float density = mcl_robust_rand_density(mcl_robust_params_default());
    if (ROBUST_TABLE_SPEC(ROBUST_SIGMA, density, &u->map, &u->robust_spec) != MCL_OK) {
        printf("gap9-mcl: robust table spec failed\n");
        run->failed = 1;
        return;
    }
    u->robust_model = (MclRobustTableModel){robust_table, ROBUST_TABLE_LEN, u->robust_spec.lo,
                                            u->robust_spec.nats_per_unit};
    u->robust_costs = (MclRobustCostMap){robust_costs, MAP_CELLS + 1, u->robust_spec.nats_per_unit};
    pi_cl_team_fork(cores, robust_worker, u);
    for (uint32_t k = 0; k < cores; k++)
        if (u->status[k] != MCL_OK) {
            printf("gap9-mcl: robust observation: worker %u status %d\n", (unsigned)k,
                   (int)u->status[k]);
            run->failed = 1;
        }
    printf("robust table %08x costs %08x weighed %08x\n",
           (unsigned)scenario_fnv1a(robust_table, ROBUST_TABLE_LEN),
           (unsigned)scenario_fnv1a(robust_costs, MAP_CELLS + 1),
           (unsigned)scenario_fnv1a(u->front.records, N * sizeof(record_t)));

    uint64_t total = 0;
    printf("ns per particle at 400 MHz, %d particles, %u cores, mean of %d updates:\n", N,
           (unsigned)cores, UPDATES);
    printf("%-12s", "step");
    for (int s = 0; s < 4; s++)
        printf(" | %11s", step_names[s]);
    printf(" | %11s\n", "total");
    printf("%-12s", "gap9-mcl");
    for (int s = 0; s < 4; s++) {
        uint32_t t = tenth_ns_per_particle(run->cycles[s]);
        total += run->cycles[s];
        printf(" | %9u.%u", (unsigned)(t / 10), (unsigned)(t % 10));
    }
    uint32_t t = tenth_ns_per_particle(total);
    printf(" | %9u.%u\n", (unsigned)(t / 10), (unsigned)(t % 10));
    printf("cycles");
    for (int s = 0; s < 4; s++)
        printf(" %s %u", step_names[s], (unsigned)run->cycles[s]);
    printf("\n");
}

int main(void)
{
    struct pi_device cluster;
    struct pi_cluster_conf conf;
    struct pi_cluster_task task;
    static struct run run;

    pi_cluster_conf_init(&conf);
    pi_open_from_conf(&cluster, &conf);
    if (pi_cluster_open(&cluster))
        pmsis_exit(-1);
    pi_cluster_send_task_to_cl(&cluster, pi_cluster_task(&task, cluster_main, &run));
    pi_cluster_close(&cluster);
    pmsis_exit(run.failed);
    return 0;
}
