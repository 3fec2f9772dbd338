/*
 * common.c — option and number parsing shared by the subcommands, and the
 * check every writing command makes before it writes: that an output path
 * is not empty, not the root and not a file the command read.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

int rq_cli_usage_error(const char *usage, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("rideq: ", stderr);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n%s\n", usage);
    return 2;
}

int rq_cli_parse_double(const char *text, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !isfinite(v)) return -1;
    *out = v;
    return 0;
}

int rq_cli_parse_list(const char *text, double **out, size_t *n)
{
    size_t cap = 1;
    for (const char *p = text; *p; p++) cap += *p == ',';
    double *v = malloc(cap * sizeof *v);
    char *copy = strdup(text);
    if (!v || !copy) {
        free(v);
        free(copy);
        return -1;
    }
    size_t k = 0;
    char *save = NULL;
    int bad = 0;
    for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save))
        if (rq_cli_parse_double(tok, &v[k++]) != 0) bad = 1;
    free(copy);
    if (bad || k == 0) {
        free(v);
        return -1;
    }
    *out = v;
    *n = k;
    return 0;
}

/* text as a number for option opt; a message naming what is wrong in err. */
static int grid_number(const char *opt, const char *text, double *v, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    *v = strtod(text, &end);
    if (end == text || *end != '\0') snprintf(err, errlen, "%s '%s' is not a number", opt, text);
    else if (errno == ERANGE && fabs(*v) > 1) snprintf(err, errlen, "%s '%s' is out of range", opt, text);
    else if (!isfinite(*v)) snprintf(err, errlen, "%s '%s' is not a finite number", opt, text);
    else return 0;
    return -1;
}

int rq_cli_freq_grid(const char *list, const char *from, const char *to, const char *points,
                     int log_, double **out, size_t *n, char *err, size_t errlen)
{
    snprintf(err, errlen, "out of memory");
    if (list) {
        size_t cap = 1;
        for (const char *p = list; *p; p++) cap += *p == ',';
        double *v = malloc(cap * sizeof *v);
        char *copy = strdup(list);
        if (!v || !copy) {
            free(v);
            free(copy);
            return -1;
        }
        size_t k = 0;
        int bad = 0;
        for (char *tok = copy, *next; !bad && tok; tok = next, k++) {
            next = strchr(tok, ',');
            if (next) *next++ = '\0';
            char opt[40];
            snprintf(opt, sizeof opt, "--freq item %zu", k + 1);
            if (!*tok) {
                snprintf(err, errlen, "%s is empty (a frequency between two commas, or none at all)", opt);
                bad = 1;
            } else if (grid_number(opt, tok, &v[k], err, errlen) != 0) {
                bad = 1;
            }
        }
        free(copy);
        if (bad) {
            free(v);
            return -1;
        }
        *out = v;
        *n = k;
        return 0;
    }
    double a, b, np;
    if (grid_number("--from", from, &a, err, errlen) || grid_number("--to", to, &b, err, errlen) ||
        grid_number("--points", points, &np, err, errlen))
        return -1;
    if (np < 1 || np > 1e7 || np != floor(np)) {
        snprintf(err, errlen, "--points must be a whole number from 1 to 10000000, got '%s'", points);
        return -1;
    }
    if (b < a) {
        snprintf(err, errlen, "--to %s is below --from %s (the grid runs upwards)", to, from);
        return -1;
    }
    if (log_ && a <= 0) {
        snprintf(err, errlen, "--log needs --from above 0, got '%s'", from);
        return -1;
    }
    size_t m = (size_t)np;
    double *v = malloc(m * sizeof *v);
    if (!v) return -1;
    for (size_t i = 0; i < m; i++) {
        double t = m > 1 ? (double)i / (double)(m - 1) : 0.0;
        v[i] = log_ ? exp(log(a) + t * (log(b) - log(a))) : a + t * (b - a);
    }
    if (m > 1) v[m - 1] = b;
    *out = v;
    *n = m;
    return 0;
}

int rq_cli_color(void)
{
    const char *nc = getenv("NO_COLOR");
    return isatty(2) && !(nc && *nc);
}

/* How to change a setting the library names (rq_diagnostic.setting) from
 * this command line: the library speaks of limits and settings, the
 * command adds its flags. */
void rq_cli_flag_note(const char *setting, char *out, size_t size)
{
    static const struct {
        const char *setting, *note;
    } notes[] = {
        {"fs_hz", "give the rate with --fs FS"},
        {"axis_column", "choose them with --axis x=COLUMN"},
        {"override_column", "set with --weighting COLUMN=W"},
        {"ignore_time", "leave out --fs to take the rate from the time column, or add --ignore-time"},
    };
    out[0] = '\0';
    if (!setting) return;
    for (int k = 0; k < RQ_LIMIT_COUNT; k++)
        if (!strcmp(setting, rq_limit_name((rq_limit)k))) {
            snprintf(out, size, "note: raise it with --limit %s=N\n", setting);
            return;
        }
    for (size_t k = 0; k < sizeof notes / sizeof notes[0]; k++)
        if (!strcmp(setting, notes[k].setting)) {
            snprintf(out, size, "note: %s\n", notes[k].note);
            return;
        }
}

/* Each diagnostic as the library renders it, then the flag that changes
 * what it names; written at once per diagnostic (stderr is unbuffered). */
static void print_diagnostics(const rq_session *s, FILE *out, int color)
{
    char small[4096], *big = NULL, note[160];
    size_t n = rq_session_diagnostic_count(s);
    for (size_t i = 0; i < n; i++) {
        rq_diagnostic d;
        if (rq_session_diagnostic(s, i, &d) != 0) continue;
        rq_cli_flag_note(d.setting, note, sizeof note);
        size_t len = rq_session_diagnostic_render(s, i, small, sizeof small, color);
        char *text = small;
        if (len + strlen(note) >= sizeof small) {
            char *nb = realloc(big, len + strlen(note) + 1);
            if (!nb) { /* the diagnostic alone, in pieces */
                fputs(small, out);
                fputs(note, out);
                continue;
            }
            big = nb;
            rq_session_diagnostic_render(s, i, big, len + 1, color);
            text = big;
        }
        memcpy(text + len, note, strlen(note) + 1);
        fwrite(text, 1, strlen(text), out);
    }
    free(big);
    int dropped = rq_session_diagnostics_dropped(s);
    if (dropped)
        fprintf(out, "rideq: note: %d more error%s not shown (raise the cap with --max-errors)\n", dropped,
                dropped == 1 ? "" : "s");
    if (rq_session_status(s) == RQ_ERR_NOMEM) fprintf(out, "rideq: error: out of memory\n");
}

int rq_cli_finish(rq_session *s)
{
    print_diagnostics(s, stderr, rq_cli_color());
    return rq_session_error_count(s) ? 2 : 0;
}

const char rq_cli_limits_help[] =
    "input limits (each a positioned error with exit 2 when exceeded):\n"
    "  --max-errors N            errors shown before stopping (default 20)\n"
    "  --limit file-bytes=N      bytes in one input file (default 67108864)\n"
    "  --limit depth=N           nesting depth of YAML collections (default 64)\n"
    "  --limit nodes=N           YAML nodes in one file (default 2000000)\n"
    "  --limit alias-nodes=N     nodes reached through aliases (default 100000)\n"
    "  --limit expr-depth=N      nesting of expressions (default 100)\n"
    "  --limit string-bytes=N    bytes in one scalar (default 65536)\n"
    "  --limit elements=N        elements of one network (default 200000)\n"
    "  --limit dofs=N            degrees of freedom of one network (default 2048)\n"
    "  --limit states=N          states of one plant (default 20000)\n"
    "  --limit matrix-entries=N  rows x columns of a matrix file (default 100000000)\n"
    "  --limit csv-rows=N        data rows of a CSV file (default 1000000000)\n"
    "  --limit csv-cols=N        columns of a CSV file (default 4096)\n";

void rq_cli_limits_init(rq_cli_limits *l)
{
    memset(l, 0, sizeof *l);
}

int rq_cli_limits_option(rq_cli_limits *l, int key, const char *v, const char *usage)
{
    double d;
    if (key == RQ_CLI_K_MAX_ERRORS) {
        if (rq_cli_parse_double(v, &d) || d < 1 || d > 1e6 || d != floor(d)) {
            rq_cli_usage_error(usage, "--max-errors needs a positive integer, got '%s'", v);
            return -1;
        }
        l->max_errors = (int)d;
        return 1;
    }
    if (key != RQ_CLI_K_LIMIT) return 0;
    const char *eq = strchr(v, '=');
    const char *names[RQ_LIMIT_COUNT];
    for (int k = 0; k < RQ_LIMIT_COUNT; k++) {
        const char *name = names[k] = rq_limit_name((rq_limit)k);
        if (eq && strlen(name) == (size_t)(eq - v) && !strncmp(v, name, (size_t)(eq - v))) {
            if (rq_cli_parse_double(eq + 1, &d) || d < 1 || d > 9e15 || d != floor(d)) {
                rq_cli_usage_error(usage, "--limit %s needs a positive integer", name);
                return -1;
            }
            l->value[k] = (long long)d;
            return 1;
        }
    }
    char word[64];
    snprintf(word, sizeof word, "%.*s", eq ? (int)(eq - v) : (int)strlen(v), v);
    const char *best = rq_suggest(word, names, RQ_LIMIT_COUNT);
    fprintf(stderr, "rideq: unknown limit '%s' (", word);
    for (int k = 0; k < RQ_LIMIT_COUNT; k++) fprintf(stderr, "%s%s", k ? ", " : "", names[k]);
    fprintf(stderr, "%s)\n", eq ? "" : "; give NAME=N");
    if (best) fprintf(stderr, "rideq: did you mean '%s'?\n", best);
    fprintf(stderr, "%s\n", usage);
    return -1;
}

int rq_cli_jobs(const rq_cli_parser *p, const char *v)
{
    double d;
    if (rq_cli_parse_double(v, &d) != 0 || d < 0 || d > 1024 || d != (int)d) {
        rq_cli_usage_error(p->usage, "%s needs a whole number from 0 (all cores) to 1024, got '%s'", p->spelled, v);
        return -1;
    }
    return (int)d;
}

void rq_cli_limits_apply(const rq_cli_limits *l, rq_session *s)
{
    if (l->max_errors) rq_session_set_max_errors(s, l->max_errors);
    for (int k = 0; k < RQ_LIMIT_COUNT; k++)
        if (l->value[k]) rq_session_set_limit(s, (rq_limit)k, l->value[k]);
}

int rq_cli_check_output(const rq_session *s, const char *path)
{
    size_t n = rq_session_file_count(s);
    const char **in = malloc((n + 1) * sizeof *in);
    if (!in) {
        fprintf(stderr, "rideq: error: out of memory\n");
        return 2;
    }
    for (size_t k = 0; k < n; k++) in[k] = rq_session_file(s, k);
    char err[PATH_MAX + 512];
    rq_status rc = rq_output_check(path, n, in, err, sizeof err);
    free(in);
    if (rc == RQ_OK) return 0;
    fprintf(stderr, "rideq: error: %s\n", err);
    return 2;
}

int rq_cli_check_outdir(const rq_session *s, const char *dir, const char *command)
{
    size_t n = s ? rq_session_file_count(s) : 0;
    const char **in = malloc((n + 1) * sizeof *in);
    if (!in) {
        fprintf(stderr, "rideq: error: out of memory\n");
        return 2;
    }
    for (size_t k = 0; k < n; k++) in[k] = rq_session_file(s, k);
    char err[PATH_MAX + 512];
    rq_status rc = rq_outdir_check(dir, command, n, in, err, sizeof err);
    free(in);
    if (rc == RQ_OK) return 0;
    fprintf(stderr, "rideq: error: %s\n", err);
    return 2;
}
