/* The embedded C user's path: bare-metal C firmware for QEMU mps2-an386
 * (Cortex-M4F) that links the graspspan staticlib (built for
 * thumbv7em-none-eabihf with the `capi` feature) through include/graspspan.h,
 * runs the reference table (the same selection as the Rust firmware) through
 * the C entry points (the filter and the complete force-closure test), checks every answer against the independent labels and
 * every certificate with its own double-precision check, measures the stack
 * of the entry points by painting, and prints "N passed, M failed" over
 * semihosting. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "graspspan.h"

struct reference_case {
    int line;
    float v[28];       /* per contact: px py pz nx ny nz mu */
    unsigned char labels[6]; /* force t0 t1 t2 t3 closure: 0 no, 1 yes, 2 either */
};
#include "table.h"

#define EITHER 2
#define SLACK 1e-5

static unsigned passed, failed;

static void record(const char *what, int line, const char *why)
{
    if (why == NULL) {
        passed++;
        return;
    }
    if (failed < 20)
        printf("FAIL %s line %d: %s\n", what, line, why);
    failed++;
}

static graspspan_grasp grasp_of(const float v[28])
{
    graspspan_grasp g;
    for (int i = 0; i < 4; i++) {
        const float *c = v + 7 * i;
        g.contacts[i].position = (graspspan_vec3){c[0], c[1], c[2]};
        g.contacts[i].normal = (graspspan_vec3){c[3], c[4], c[5]};
        g.contacts[i].mu = c[6];
    }
    return g;
}

/* ---- Certificate check in double, written from the published contract:
 * force  v.n^ >= |v| sin(t) - 1e-5 |v|;
 * torque u = v x r, r = p - o: u.n^ >= |u| sin(t) - 1e-5 |v||r|,
 * with n^ the unit normal and sin(t) = mu / sqrt(1 + mu^2). */
typedef struct { double x, y, z; } d3;

static d3 wide(graspspan_vec3 a) { return (d3){a.x, a.y, a.z}; }
static double dot(d3 a, d3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double len(d3 a) { return sqrt(dot(a, a)); }
static d3 cross(d3 a, d3 b)
{
    return (d3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

static bool dual_cone_holds(const graspspan_contact *c, d3 u, double slack)
{
    d3 n = wide(c->normal);
    double mu = c->mu;
    return dot(u, n) / len(n) >= len(u) * (mu / sqrt(1.0 + mu * mu)) - slack;
}

static bool force_certificate_holds(const graspspan_grasp *g, graspspan_vec3 v)
{
    d3 w = wide(v);
    if (!(len(w) > 0.0))
        return false;
    for (int i = 0; i < 4; i++)
        if (!dual_cone_holds(&g->contacts[i], w, SLACK * len(w)))
            return false;
    return true;
}

static bool torque_certificate_holds(const graspspan_grasp *g, graspspan_vec3 origin, graspspan_vec3 v)
{
    d3 w = wide(v), o = wide(origin);
    if (!(len(w) > 0.0))
        return false;
    for (int i = 0; i < 4; i++) {
        d3 p = wide(g->contacts[i].position);
        d3 r = {p.x - o.x, p.y - o.y, p.z - o.z};
        if (!dual_cone_holds(&g->contacts[i], cross(w, r), SLACK * len(w) * len(r)))
            return false;
    }
    return true;
}

/* Wrench certificate (force, torque) about origin: for every contact,
 * g = force + torque x (p - o) must satisfy
 * g.n^ >= |g| sin(t) - 1e-5 (|force| + |torque| |p - o|). */
static bool wrench_certificate_holds(const graspspan_grasp *g, const graspspan_closure *c)
{
    d3 f = wide(c->certificate_force), t = wide(c->certificate_torque), o = wide(c->certificate_origin);
    if (!(len(f) + len(t) > 0.0))
        return false;
    for (int i = 0; i < 4; i++) {
        d3 p = wide(g->contacts[i].position);
        d3 r = {p.x - o.x, p.y - o.y, p.z - o.z};
        d3 tr = cross(t, r);
        d3 w = {f.x + tr.x, f.y + tr.y, f.z + tr.z};
        if (!dual_cone_holds(&g->contacts[i], w, SLACK * (len(f) + len(t) * len(r))))
            return false;
    }
    return true;
}

static bool is_zero(graspspan_vec3 v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

/* ---- Stack painting: fill the free stack below the current stack pointer,
 * call, and find the deepest overwritten word. No interrupts are enabled. */
#define PAINTED 8192u
#define PATTERN 0xC0DE57ACu

static const graspspan_grasp *volatile stack_probe_grasp;
static graspspan_report stack_probe_report;
static bool stack_probe_passes;
static graspspan_closure stack_probe_closure;
static graspspan_status stack_probe_status;

static void call_filter_report(void)
{
    stack_probe_status = graspspan_filter_report(stack_probe_grasp, &stack_probe_report);
}

static void call_filter(void)
{
    stack_probe_status = graspspan_filter(stack_probe_grasp, &stack_probe_passes);
}

static void call_force_closure(void)
{
    stack_probe_status = graspspan_force_closure(stack_probe_grasp, &stack_probe_closure);
}

__attribute__((noinline)) static unsigned stack_used(void (*volatile call)(void))
{
    uintptr_t sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    volatile uint32_t *top = (volatile uint32_t *)(sp & ~(uintptr_t)3);
    volatile uint32_t *bottom = top - PAINTED / 4;
    for (volatile uint32_t *a = bottom; a < top; a++)
        *a = PATTERN;
    call();
    volatile uint32_t *a = bottom;
    while (a < top && *a == PATTERN)
        a++;
    return (unsigned)((uintptr_t)top - (uintptr_t)a);
}

static unsigned stack_filter, stack_filter_report, stack_force_closure;

/* Baseline facets for graspspan_force_closure_gjk (the paper's linearization). */
#define GJK_FACETS 8u

/* ---- The checks. Each returns NULL on success or what went wrong. */
static const char *check_case(const struct reference_case *rc, const graspspan_grasp *g)
{
    graspspan_report r;
    stack_probe_grasp = g;
    unsigned used = stack_used(call_filter_report);
    stack_filter_report = used > stack_filter_report ? used : stack_filter_report;
    if (stack_probe_status != GRASPSPAN_STATUS_OK)
        return "graspspan_filter_report refused a valid grasp";
    r = stack_probe_report;
    bool answers[5] = {r.forces_span, r.torques_span[0], r.torques_span[1], r.torques_span[2],
                       r.torques_span[3]};
    bool all = true;
    for (int t = 0; t < 5; t++) {
        if (rc->labels[t] != EITHER && answers[t] != (rc->labels[t] == 1))
            return t == 0 ? "force answer differs from its label" : "torque answer differs from its label";
        all = all && answers[t];
    }
    if (r.passes != all)
        return "passes is not the conjunction of the five answers";
    if (r.forces_span ? !is_zero(r.force_certificate) : !force_certificate_holds(g, r.force_certificate))
        return "force certificate";
    for (int k = 0; k < 4; k++) {
        graspspan_vec3 o = g->contacts[k].position, v = r.torque_certificates[k];
        if (r.torques_span[k] ? !is_zero(v) : !torque_certificate_holds(g, o, v))
            return "torque certificate";
    }
    used = stack_used(call_filter);
    stack_filter = used > stack_filter ? used : stack_filter;
    if (stack_probe_status != GRASPSPAN_STATUS_OK || stack_probe_passes != r.passes)
        return "graspspan_filter disagrees with graspspan_filter_report";
    bool spans = !r.forces_span;
    if (graspspan_forces_span(g->contacts, 4, &spans) != GRASPSPAN_STATUS_OK || spans != r.forces_span)
        return "graspspan_forces_span disagrees with the report";
    for (int k = 0; k < 4; k++) {
        spans = !r.torques_span[k];
        if (graspspan_torques_span(g->contacts, 4, g->contacts[k].position, &spans) != GRASPSPAN_STATUS_OK ||
            spans != r.torques_span[k])
            return "graspspan_torques_span disagrees with the report";
    }
    if (rc->labels[5] == 1 && !r.passes)
        return "a force-closure grasp (label) was rejected by the filter";
    used = stack_used(call_force_closure);
    stack_force_closure = used > stack_force_closure ? used : stack_force_closure;
    if (stack_probe_status != GRASPSPAN_STATUS_OK)
        return "graspspan_force_closure refused a valid grasp";
    graspspan_closure c = stack_probe_closure;
    if (rc->labels[5] != EITHER && c.force_closure != (rc->labels[5] == 1))
        return "graspspan_force_closure differs from the closure label";
    if (c.force_closure && !r.passes)
        return "graspspan_force_closure accepted a grasp the filter rejected";
    if (!c.force_closure && !wrench_certificate_holds(g, &c))
        return "graspspan_force_closure certificate";
    graspspan_closure lin;
    if (graspspan_force_closure_gjk(g, GJK_FACETS, &lin) != GRASPSPAN_STATUS_OK)
        return "graspspan_force_closure_gjk refused a valid grasp";
    /* The linearized (inscribed pyramid) test only says yes when it proves it. */
    if (lin.force_closure && rc->labels[5] == 0)
        return "graspspan_force_closure_gjk called a non-closure grasp force closure";
    return NULL;
}

static const char *check_bad(const float v[28])
{
    graspspan_grasp g = grasp_of(v);
    graspspan_report r;
    bool b;
    graspspan_status s;
    if ((s = graspspan_filter(&g, &b)) == GRASPSPAN_STATUS_OK)
        return "graspspan_filter accepted a bad grasp";
    if (graspspan_status_str(s) == NULL)
        return "graspspan_status_str returned NULL";
    if (graspspan_filter_report(&g, &r) == GRASPSPAN_STATUS_OK)
        return "graspspan_filter_report accepted a bad grasp";
    if (graspspan_filter_batch(&g, 1, &b) == GRASPSPAN_STATUS_OK || b)
        return "graspspan_filter_batch accepted a bad grasp";
    if (graspspan_forces_span(g.contacts, 4, &b) == GRASPSPAN_STATUS_OK)
        return "graspspan_forces_span accepted a bad grasp";
    graspspan_vec3 zero = {0.0f, 0.0f, 0.0f};
    if (graspspan_torques_span(g.contacts, 4, zero, &b) == GRASPSPAN_STATUS_OK)
        return "graspspan_torques_span accepted a bad grasp";
    graspspan_closure c;
    if (graspspan_force_closure(&g, &c) == GRASPSPAN_STATUS_OK)
        return "graspspan_force_closure accepted a bad grasp";
    if (graspspan_force_closure_gjk(&g, GJK_FACETS, &c) == GRASPSPAN_STATUS_OK)
        return "graspspan_force_closure_gjk accepted a bad grasp";
    return NULL;
}

static const char *check_arguments(const graspspan_grasp *g)
{
    graspspan_report r;
    graspspan_closure c;
    bool b;
    graspspan_vec3 zero = {0.0f, 0.0f, 0.0f};
    if (graspspan_filter(NULL, &b) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_filter(g, NULL) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_filter_report(NULL, &r) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_filter_report(g, NULL) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_forces_span(NULL, 4, &b) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_torques_span(g->contacts, 4, zero, NULL) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_force_closure(NULL, &c) != GRASPSPAN_STATUS_NULL_POINTER ||
        graspspan_force_closure(g, NULL) != GRASPSPAN_STATUS_NULL_POINTER)
        return "a NULL pointer was not refused with GRASPSPAN_STATUS_NULL_POINTER";
    if (graspspan_forces_span(g->contacts, 0, &b) != GRASPSPAN_STATUS_INVALID_ARGUMENT ||
        graspspan_forces_span(g->contacts, 5, &b) != GRASPSPAN_STATUS_INVALID_ARGUMENT ||
        graspspan_torques_span(g->contacts, 0, zero, &b) != GRASPSPAN_STATUS_INVALID_ARGUMENT)
        return "a contact count outside 1..=4 was not refused with GRASPSPAN_STATUS_INVALID_ARGUMENT";
    if (graspspan_status_str(12345) == NULL || graspspan_version() == NULL)
        return "graspspan_status_str / graspspan_version returned NULL";
    return NULL;
}

static graspspan_grasp grasps[CASE_COUNT];
static bool batch[CASE_COUNT];

int main(void)
{
    printf("graspspan C firmware: thumbv7em-none-eabihf staticlib, version %s\n", graspspan_version());
    for (int i = 0; i < CASE_COUNT; i++) {
        grasps[i] = grasp_of(CASES[i].v);
        record("grasps.txt", CASES[i].line, check_case(&CASES[i], &grasps[i]));
    }
    const char *why = NULL;
    if (graspspan_filter_batch(grasps, CASE_COUNT, batch) != GRASPSPAN_STATUS_OK)
        why = "graspspan_filter_batch refused the reference table";
    for (int i = 0; why == NULL && i < CASE_COUNT; i++) {
        bool one;
        if (graspspan_filter(&grasps[i], &one) != GRASPSPAN_STATUS_OK || one != batch[i])
            why = "graspspan_filter_batch disagrees with graspspan_filter";
    }
    record("batch", 0, why);
    for (int i = 0; i < BAD_COUNT; i++)
        record("bad.txt", i, check_bad(BAD[i]));
    record("arguments", 0, check_arguments(&grasps[0]));
    printf("stack: graspspan_filter %u bytes, graspspan_filter_report %u bytes, "
           "graspspan_force_closure %u bytes%s\n",
           stack_filter, stack_filter_report, stack_force_closure,
           stack_force_closure >= PAINTED ? " (painted area exhausted)" : "");
    printf("%d reference grasps, %d bad grasps\n", CASE_COUNT, BAD_COUNT);
    printf("%u passed, %u failed\n", passed, failed);
    fflush(stdout);
    return failed == 0 ? 0 : 1;
}
