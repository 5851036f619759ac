/* A small FMI 3.0 Co-Simulation host for the platform tests, the FMI 3.0 sibling of fmu_host.c:
 * the same source is compiled for x86_64 Linux (gcc, dlopen), for Windows (mingw, LoadLibrary;
 * run under Wine) and for aarch64 Linux (zig cc; run under qemu-aarch64), loads one FMU's
 * library, and prints a digest of every output of every step, so the platforms can be compared
 * bit for bit, and with the FMI 2.0 library of the same FMU.
 *
 *   fmu_host3 LIBRARY PLAN            run the plan, print "digest <hex> ..." on success
 *   fmu_host3 LIBRARY PLAN --probe    the library is a panic-probe test build: show that a panic
 *                                     inside it returns fmi3Fatal and the host lives on
 *
 * PLAN is the format of fmu_host.c, element by element, with FMI 3.0 value references:
 *   token T | foreign_token T | steps N | step H
 *   in VR BASE AMP PERIOD      one element of a Float64 input: BASE + AMP * triangle(k, PERIOD)
 *   out r|i|b VR              one element of an output to digest (Float64, Int32, Boolean)
 * Consecutive records with the same VR are the elements of one array variable, in the
 * standard's row-major order: the host sets and gets each array with one value reference and
 * its element count. Reals are the 16 hex digits of their IEEE-754 bits.
 *
 * The digest folds exactly the bytes fmu_host.c folds (every output value in the plan's order;
 * Booleans as 32-bit 0/1, since fmi3Boolean is a C bool and fmi2Boolean an int), so where the
 * FMI 3.0 arrays are the FMI 2.0 scalars in the same order, the two hosts print the same digest
 * for the same FMU. The co-simulation runs without event mode and without early return: the
 * FMU then behaves as its FMI 2.0 twin (issue 18). Exit code 0 when every check held.
 *
 * Compile with -ffp-contract=off (as fmu_host.c): the inputs' `BASE + AMP * triangle` must not
 * become a fused multiply-add, which clang (zig cc) emits by default on aarch64. */
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t h, const char *name) { return (void *)GetProcAddress(h, name); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t h, const char *name) { return dlsym(h, name); }
#endif

/* The FMI 3.0 types this host needs (as fmi3PlatformTypes.h and fmi3FunctionTypes.h define
 * them). */
typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef int32_t fmi3Int32;
typedef bool fmi3Boolean;
typedef const char *fmi3String;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String,
                                       fmi3String);
typedef void (*fmi3IntermediateUpdateCallback)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean,
                                               fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                               fmi3Boolean *, fmi3Float64 *);

typedef fmi3Instance (*InstantiateCoSimulation)(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                                fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                                const fmi3ValueReference *, size_t,
                                                fmi3InstanceEnvironment, fmi3LogMessageCallback,
                                                fmi3IntermediateUpdateCallback);
typedef void (*FreeInstance)(fmi3Instance);
typedef fmi3Status (*EnterInitializationMode)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64,
                                              fmi3Boolean, fmi3Float64);
typedef fmi3Status (*Simple)(fmi3Instance);
typedef fmi3Status (*SetDebugLogging)(fmi3Instance, fmi3Boolean, size_t, const fmi3String *);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Float64 *,
                                 size_t);
typedef fmi3Status (*SetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t,
                                 const fmi3Float64 *, size_t);
typedef fmi3Status (*GetInt32)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Int32 *,
                               size_t);
typedef fmi3Status (*GetBoolean)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Boolean *,
                                 size_t);
typedef fmi3Status (*DoStep)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                             fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);

static struct {
    InstantiateCoSimulation instantiate;
    FreeInstance free_instance;
    EnterInitializationMode enter_init;
    Simple exit_init, terminate;
    SetDebugLogging set_debug_logging;
    GetFloat64 get_float64;
    SetFloat64 set_float64;
    GetInt32 get_int32;
    GetBoolean get_boolean;
    DoStep do_step;
} api;

static int log_count, log_errors;
static int env_tag; /* the instance environment: every log call must pass it back */
static int env_wrong;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    log_count++;
    if (env != &env_tag) env_wrong++;
    if (status >= fmi3Error) log_errors++;
    if (getenv("FMU_HOST_VERBOSE"))
        fprintf(stderr, "[%d %s] %s\n", status, category ? category : "?",
                message ? message : "");
}

#define MAX_VARS 512
static char token[256], foreign_token[256];
static long steps = 1000;
static double step = 1e-3;

/* The elements of one kind of variable, and the value references of the arrays they form. */
typedef struct {
    int n;                           /* elements */
    fmi3ValueReference vr[MAX_VARS]; /* one per array */
    int nvr;
} Vars;
static Vars inputs, reals, ints, bools;
static double in_base[MAX_VARS], in_amp[MAX_VARS];
static long in_period[MAX_VARS];

static int add(Vars *v, fmi3ValueReference vr) {
    if (v->n >= MAX_VARS) return 0;
    /* A new array unless it continues the last one (the same value reference). */
    if (v->nvr == 0 || v->vr[v->nvr - 1] != vr) v->vr[v->nvr++] = vr;
    v->n++;
    return 1;
}

static int fail(const char *what) {
    fprintf(stderr, "fmu_host3: %s\n", what);
    return 1;
}

/* The double whose IEEE-754 bits are the 16 hex digits of `text`. */
static int parse_bits(const char *text, double *out) {
    uint64_t bits = 0;
    int n = 0;
    for (; text[n]; n++) {
        char ch = text[n];
        int d = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
        if (d < 0 || n >= 16) return 0;
        bits = bits << 4 | (uint64_t)d;
    }
    memcpy(out, &bits, sizeof bits);
    return n == 16;
}

static int read_bits(FILE *f, double *out) {
    char text[32];
    return fscanf(f, "%31s", text) == 1 && parse_bits(text, out);
}

static int read_plan(const char *path) {
    char key[64];
    FILE *f = fopen(path, "r");
    if (!f) return fail("cannot open the plan");
    while (fscanf(f, "%63s", key) == 1) {
        int ok = 1;
        if (!strcmp(key, "token")) ok = fscanf(f, "%255s", token) == 1;
        else if (!strcmp(key, "foreign_token")) ok = fscanf(f, "%255s", foreign_token) == 1;
        else if (!strcmp(key, "steps")) ok = fscanf(f, "%ld", &steps) == 1;
        else if (!strcmp(key, "step")) ok = read_bits(f, &step);
        else if (!strcmp(key, "in")) {
            unsigned vr;
            int i = inputs.n;
            ok = fscanf(f, "%u", &vr) == 1 && i < MAX_VARS && read_bits(f, &in_base[i]) &&
                 read_bits(f, &in_amp[i]) && fscanf(f, "%ld", &in_period[i]) == 1 &&
                 in_period[i] > 0 && add(&inputs, vr);
        } else if (!strcmp(key, "out")) {
            char kind[4];
            unsigned vr;
            ok = fscanf(f, "%3s %u", kind, &vr) == 2;
            if (ok && kind[0] == 'r') ok = add(&reals, vr);
            else if (ok && kind[0] == 'i') ok = add(&ints, vr);
            else if (ok && kind[0] == 'b') ok = add(&bools, vr);
            else ok = 0;
        } else ok = 0;
        if (!ok) {
            fclose(f);
            return fail("malformed plan");
        }
    }
    fclose(f);
    return token[0] && foreign_token[0] ? 0 : fail("the plan names no token or foreign_token");
}

/* FNV-1a, 64 bits: the same fold as fmu_host.c. */
static uint64_t digest = 1469598103934665603ull;
static void fold(const void *p, size_t n) {
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; i++) {
        digest ^= b[i];
        digest *= 1099511628211ull;
    }
}

/* A triangle wave in [-1, 1] with the given period in steps: exact basic operations only. */
static double triangle(long k, long period, long shift) {
    double x = (double)((k + shift) % period) / (double)period;
    return x < 0.5 ? 4.0 * x - 1.0 : 3.0 - 4.0 * x;
}

static fmi3Status worst = fmi3OK;
static long calls;
static void note(fmi3Status s) {
    calls++;
    if (s > worst) worst = s;
}

static void set_inputs(fmi3Instance c, long k) {
    fmi3Float64 u[MAX_VARS];
    if (inputs.n == 0) return;
    for (int i = 0; i < inputs.n; i++)
        u[i] = in_base[i] + in_amp[i] * triangle(k, in_period[i], 7 * i);
    note(api.set_float64(c, inputs.vr, (size_t)inputs.nvr, u, (size_t)inputs.n));
}

static void digest_outputs(fmi3Instance c) {
    fmi3Float64 r[MAX_VARS];
    fmi3Int32 n[MAX_VARS];
    fmi3Boolean b[MAX_VARS];
    int32_t b32[MAX_VARS];
    if (reals.n) {
        note(api.get_float64(c, reals.vr, (size_t)reals.nvr, r, (size_t)reals.n));
        fold(r, sizeof r[0] * (size_t)reals.n);
    }
    if (ints.n) {
        note(api.get_int32(c, ints.vr, (size_t)ints.nvr, n, (size_t)ints.n));
        fold(n, sizeof n[0] * (size_t)ints.n);
    }
    if (bools.n) {
        note(api.get_boolean(c, bools.vr, (size_t)bools.nvr, b, (size_t)bools.n));
        for (int i = 0; i < bools.n; i++) b32[i] = b[i] ? 1 : 0;
        fold(b32, sizeof b32[0] * (size_t)bools.n);
    }
}

static fmi3Instance instantiate(const char *with_token) {
    return api.instantiate("host", with_token, "file:///nowhere", false, true, false, false, NULL,
                           0, &env_tag, logger, NULL);
}

static fmi3Instance start(void) {
    fmi3Instance c = instantiate(token);
    if (!c) return NULL;
    note(api.enter_init(c, false, 0.0, 0.0, false, 0.0));
    set_inputs(c, 0);
    note(api.exit_init(c));
    return c;
}

static int do_step(fmi3Instance c, double t) {
    fmi3Boolean event = true, terminate = true, early = true;
    fmi3Float64 last = -1.0;
    note(api.do_step(c, t, step, true, &event, &terminate, &early, &last));
    /* Without event mode and early return: no event, no early return, the whole step done. */
    double off = last - (t + step);
    if (early || event || terminate || off > 1e-12 || off < -1e-12) {
        fprintf(stderr,
                "fmu_host3: fmi3DoStep at %.17g: eventHandlingNeeded %d terminateSimulation %d "
                "earlyReturn %d lastSuccessfulTime %.17g\n",
                t, event, terminate, early, last);
        return 0;
    }
    return 1;
}

static int probe(void) {
    const char *cats[] = {"panic-probe"};
    fmi3Instance c = start();
    if (!c) return fail("instantiate failed");
    fmi3Status s = api.set_debug_logging(c, true, 1, cats);
    if (s != fmi3Fatal) {
        fprintf(stderr, "fmu_host3: the probe returned status %d, not fmi3Fatal\n", s);
        return 1;
    }
    int logged = log_errors;
    api.free_instance(c);
    /* The host lives on, and so does the library: a new instance steps normally. */
    c = start();
    if (!c) return fail("instantiate after the fenced panic failed");
    worst = fmi3OK;
    if (!do_step(c, 0.0)) return fail("the step after the fenced panic was not a whole step");
    digest_outputs(c);
    note(api.terminate(c));
    api.free_instance(c);
    if (worst > fmi3Warning) return fail("the instance after the fenced panic did not step");
    printf("fenced status %d logged %d\n", s, logged);
    return logged > 0 ? 0 : fail("the fenced panic was not logged");
}

int main(int argc, char **argv) {
    if (argc < 3) return fail("usage: fmu_host3 LIBRARY PLAN [--probe]");
    if (read_plan(argv[2])) return 1;
    lib_t h = lib_open(argv[1]);
    if (!h) return fail("cannot load the library");
#define SYM(field, name)                                     \
    if (!(*(void **)&api.field = lib_sym(h, name))) {        \
        fprintf(stderr, "fmu_host3: %s is missing\n", name); \
        return 1;                                            \
    }
    SYM(instantiate, "fmi3InstantiateCoSimulation");
    SYM(free_instance, "fmi3FreeInstance");
    SYM(enter_init, "fmi3EnterInitializationMode");
    SYM(exit_init, "fmi3ExitInitializationMode");
    SYM(terminate, "fmi3Terminate");
    SYM(set_debug_logging, "fmi3SetDebugLogging");
    SYM(get_float64, "fmi3GetFloat64");
    SYM(set_float64, "fmi3SetFloat64");
    SYM(get_int32, "fmi3GetInt32");
    SYM(get_boolean, "fmi3GetBoolean");
    SYM(do_step, "fmi3DoStep");
    if (lib_sym(h, "fmi2Instantiate")) return fail("an FMI 3.0 library exports fmi2Instantiate");

    /* Another FMU's instantiation token is refused, with a message through the logger. */
    int errors_before = log_errors;
    fmi3Instance other = instantiate(foreign_token);
    if (other) {
        api.free_instance(other);
        return fail("a foreign instantiation token was accepted");
    }
    if (log_errors == errors_before)
        return fail("the foreign instantiation token was refused without a message");

    if (argc > 3 && !strcmp(argv[3], "--probe")) return probe();

    fmi3Instance c = start();
    if (!c) return fail("the FMU's own instantiation token was refused");
    digest_outputs(c);
    double t = 0.0;
    for (long k = 0; k < steps; k++) {
        if (!do_step(c, t)) return fail("a step was not a whole step");
        t = (double)(k + 1) * step;
        set_inputs(c, k + 1);
        digest_outputs(c);
    }
    note(api.terminate(c));
    api.free_instance(c);
    if (env_wrong) return fail("a log call passed another instance environment");
    char hex[17];
    for (int i = 0; i < 16; i++) hex[i] = "0123456789abcdef"[(digest >> (60 - 4 * i)) & 15];
    hex[16] = 0;
    printf("digest %s calls %ld worst %d logs %d\n", hex, calls, worst, log_count);
    return worst <= fmi3Warning ? 0 : fail("a call returned an error status");
}
