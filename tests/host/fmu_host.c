/* A small FMI 2.0 Co-Simulation host for the platform tests: the same source is compiled for
 * Linux (gcc, dlopen) and for Windows (mingw, LoadLibrary; run under Wine), loads one FMU's
 * library, and prints a digest of every output of every step, so the two platforms can be
 * compared bit for bit.
 *
 *   fmu_host LIBRARY PLAN            run the plan, print "digest <hex> ..." on success
 *   fmu_host LIBRARY PLAN --probe    the library is a panic-probe test build: show that a panic
 *                                    inside it returns fmi2Fatal and the host lives on
 *
 * PLAN is a text file of whitespace-separated records (written by tests/platforms.rs from the
 * FMU's modelDescription.xml):
 *   guid G | foreign_guid G | steps N | step H
 *   in VR BASE AMP PERIOD      a Real input: BASE + AMP * triangle(k, PERIOD) at step k
 *   out r|i|b VR              an output to digest (Real, Integer, Boolean)
 * Reals (H, BASE, AMP) are written as the 16 hex digits of their IEEE-754 bits, so no decimal
 * conversion of either C library is involved, and the inputs use only additions,
 * multiplications and divisions (no maths library): both hosts feed the library the same bits.
 * Exit code 0 when every check held. Compile with -ffp-contract=off: `BASE + AMP * triangle` must
 * not become a fused multiply-add where the target has one (clang does so by default on
 * aarch64), or the hosts feed different bits. */
#include <stdarg.h>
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

/* The FMI 2.0 types this host needs (fmi2TypesPlatform.h, fmi2FunctionTypes.h). */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Status; /* OK 0, Warning 1, Discard 2, Error 3, Fatal 4, Pending 5 */
enum { fmi2OK = 0, fmi2Warning = 1, fmi2Error = 3, fmi2Fatal = 4 };
enum { fmi2ModelExchange = 0, fmi2CoSimulation = 1 };

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                      fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
typedef fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

static struct {
    Instantiate instantiate;
    FreeInstance free_instance;
    SetupExperiment setup_experiment;
    Simple enter_init, exit_init, terminate;
    SetDebugLogging set_debug_logging;
    GetReal get_real;
    SetReal set_real;
    GetInteger get_integer;
    GetBoolean get_boolean;
    DoStep do_step;
} api;

static int log_count, log_errors;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[2048];
    va_list ap;
    (void)env;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message ? message : "", ap);
    va_end(ap);
    log_count++;
    if (status >= fmi2Error) log_errors++;
    if (getenv("FMU_HOST_VERBOSE"))
        fprintf(stderr, "[%s %d %s] %s\n", name ? name : "?", status, category ? category : "?",
                text);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define MAX_VARS 512
static char guid[256], foreign_guid[256];
static long steps = 1000;
static double step = 1e-3;
static int n_in, n_real, n_int, n_bool;
static fmi2ValueReference in_vr[MAX_VARS], real_vr[MAX_VARS], int_vr[MAX_VARS], bool_vr[MAX_VARS];
static double in_base[MAX_VARS], in_amp[MAX_VARS];
static long in_period[MAX_VARS];

static int fail(const char *what) {
    fprintf(stderr, "fmu_host: %s\n", what);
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
        if (!strcmp(key, "guid")) ok = fscanf(f, "%255s", guid) == 1;
        else if (!strcmp(key, "foreign_guid")) ok = fscanf(f, "%255s", foreign_guid) == 1;
        else if (!strcmp(key, "steps")) ok = fscanf(f, "%ld", &steps) == 1;
        else if (!strcmp(key, "step")) ok = read_bits(f, &step);
        else if (!strcmp(key, "in") && n_in < MAX_VARS) {
            ok = fscanf(f, "%u", &in_vr[n_in]) == 1 && read_bits(f, &in_base[n_in]) &&
                 read_bits(f, &in_amp[n_in]) && fscanf(f, "%ld", &in_period[n_in]) == 1 &&
                 in_period[n_in] > 0;
            n_in++;
        } else if (!strcmp(key, "out")) {
            char kind[4];
            unsigned vr;
            ok = fscanf(f, "%3s %u", kind, &vr) == 2;
            if (ok && kind[0] == 'r' && n_real < MAX_VARS) real_vr[n_real++] = vr;
            else if (ok && kind[0] == 'i' && n_int < MAX_VARS) int_vr[n_int++] = vr;
            else if (ok && kind[0] == 'b' && n_bool < MAX_VARS) bool_vr[n_bool++] = vr;
            else ok = 0;
        } else ok = 0;
        if (!ok) {
            fclose(f);
            return fail("malformed plan");
        }
    }
    fclose(f);
    return guid[0] && foreign_guid[0] ? 0 : fail("the plan names no guid or foreign_guid");
}

/* FNV-1a, 64 bits, over the bytes of every output value of every step, in the plan's order
 * (Reals as IEEE-754 doubles, Integers and Booleans as 32-bit ints; every target is
 * little-endian). Statuses are not folded in: `worst` reports them. tests/host/fmu_host3.c
 * digests the same bytes, so an FMI 3.0 library with the same outputs gives the same digest. */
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

static int worst = fmi2OK;
static long calls;
static void note(fmi2Status s) {
    calls++;
    if (s > worst) worst = s;
}

static void set_inputs(fmi2Component c, long k) {
    fmi2Real u[MAX_VARS];
    if (n_in == 0) return;
    for (int i = 0; i < n_in; i++) u[i] = in_base[i] + in_amp[i] * triangle(k, in_period[i], 7 * i);
    note(api.set_real(c, in_vr, (size_t)n_in, u));
}

static void digest_outputs(fmi2Component c) {
    fmi2Real r[MAX_VARS];
    fmi2Integer n[MAX_VARS];
    fmi2Boolean b[MAX_VARS];
    if (n_real) {
        note(api.get_real(c, real_vr, (size_t)n_real, r));
        fold(r, sizeof r[0] * (size_t)n_real);
    }
    if (n_int) {
        note(api.get_integer(c, int_vr, (size_t)n_int, n));
        fold(n, sizeof n[0] * (size_t)n_int);
    }
    if (n_bool) {
        note(api.get_boolean(c, bool_vr, (size_t)n_bool, b));
        fold(b, sizeof b[0] * (size_t)n_bool);
    }
}

static fmi2Component start(void) {
    fmi2Component c = api.instantiate("host", fmi2CoSimulation, guid, "file:///nowhere",
                                      &callbacks, 0, 1);
    if (!c) return NULL;
    note(api.setup_experiment(c, 0, 0.0, 0.0, 0, 0.0));
    note(api.enter_init(c));
    set_inputs(c, 0);
    note(api.exit_init(c));
    return c;
}

static int probe(void) {
    const char *cats[] = {"panic-probe"};
    fmi2Component c = start();
    if (!c) return fail("instantiate failed");
    fmi2Status s = api.set_debug_logging(c, 1, 1, cats);
    if (s != fmi2Fatal) {
        fprintf(stderr, "fmu_host: the probe returned status %d, not fmi2Fatal\n", s);
        return 1;
    }
    int logged = log_errors;
    api.free_instance(c);
    /* The host lives on, and so does the library: a new instance steps normally. */
    c = start();
    if (!c) return fail("instantiate after the fenced panic failed");
    worst = fmi2OK;
    note(api.do_step(c, 0.0, step, 1));
    digest_outputs(c);
    note(api.terminate(c));
    api.free_instance(c);
    if (worst > fmi2Warning) return fail("the instance after the fenced panic did not step");
    printf("fenced status %d logged %d\n", s, logged);
    return logged > 0 ? 0 : fail("the fenced panic was not logged");
}

int main(int argc, char **argv) {
    if (argc < 3) return fail("usage: fmu_host LIBRARY PLAN [--probe]");
    if (read_plan(argv[2])) return 1;
    lib_t h = lib_open(argv[1]);
    if (!h) return fail("cannot load the library");
#define SYM(field, name)                                    \
    if (!(*(void **)&api.field = lib_sym(h, name))) {       \
        fprintf(stderr, "fmu_host: %s is missing\n", name); \
        return 1;                                           \
    }
    SYM(instantiate, "fmi2Instantiate");
    SYM(free_instance, "fmi2FreeInstance");
    SYM(setup_experiment, "fmi2SetupExperiment");
    SYM(enter_init, "fmi2EnterInitializationMode");
    SYM(exit_init, "fmi2ExitInitializationMode");
    SYM(terminate, "fmi2Terminate");
    SYM(set_debug_logging, "fmi2SetDebugLogging");
    SYM(get_real, "fmi2GetReal");
    SYM(set_real, "fmi2SetReal");
    SYM(get_integer, "fmi2GetInteger");
    SYM(get_boolean, "fmi2GetBoolean");
    SYM(do_step, "fmi2DoStep");

    /* Another FMU's GUID is refused, with a message through the logger. */
    int errors_before = log_errors;
    fmi2Component other = api.instantiate("host", fmi2CoSimulation, foreign_guid,
                                          "file:///nowhere", &callbacks, 0, 1);
    if (other) {
        api.free_instance(other);
        return fail("a foreign GUID was accepted");
    }
    if (log_errors == errors_before) return fail("the foreign GUID was refused without a message");

    if (argc > 3 && !strcmp(argv[3], "--probe")) return probe();

    fmi2Component c = start();
    if (!c) return fail("the FMU's own GUID was refused");
    digest_outputs(c);
    double t = 0.0;
    for (long k = 0; k < steps; k++) {
        note(api.do_step(c, t, step, 1));
        t = (double)(k + 1) * step;
        set_inputs(c, k + 1);
        digest_outputs(c);
    }
    note(api.terminate(c));
    api.free_instance(c);
    char hex[17];
    for (int i = 0; i < 16; i++) hex[i] = "0123456789abcdef"[(digest >> (60 - 4 * i)) & 15];
    hex[16] = 0;
    printf("digest %s calls %ld worst %d logs %d\n", hex, calls, worst, log_count);
    return worst <= fmi2Warning ? 0 : fail("a call returned an error status");
}
