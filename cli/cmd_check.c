/*
 * cmd_check.c — `rideq check FILE...`: load, validate and resolve each file;
 * print diagnostics, nothing when clean.  A study with batch sections
 * (sweep:, population:, optimize:) is then loaded as `sweep` and `optimize`
 * load it (rq_batch_load), so that check passes exactly what they accept:
 * steps, grid sizes and sample counts included.
 *
 * --json prints every diagnostic as data instead (one document on stdout,
 * schemas/diagnostics.schema.json): severity, file, line, column, the end
 * of the range, code, message, the setting it names with the flag that
 * changes it, and the notes with their positions — what the text shows,
 * field by field, for editors and CI.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq check [--json] [--set PATH=VALUE]... [--max-errors N] [--limit NAME=N]... FILE...";

static const rq_cli_help help = {
    usage,
    "Validate each FILE against its kind's schema and resolve params, expressions\n"
    "and `use:` includes (and, for networks, elaborate them; for studies with\n"
    "sweep:, population: or optimize:, check those sections as `rideq sweep` does).\n"
    "Prints diagnostics to stderr, GCC-style (file:line:col: error: message, the\n"
    "source line, a caret, notes), and nothing when every file is clean.",
    "  --json              print the diagnostics as one JSON document on stdout\n"
    "                      (schemas/diagnostics.schema.json) instead of text\n"
    "  --set PATH=VALUE    check a study with a parameter overridden, as `rideq run\n"
    "                      --set` would (repeatable; docs/batch.md)\n"
    "  -h, --help          this text\n",
    1,
    "  0  every file is clean (warnings allowed)\n"
    "  2  an error in some file, or bad usage\n",
    "  rideq check examples/helicopter/study.yaml\n"
    "  rideq check --json examples/helicopter/*.yaml\n",
};

/* ---- JSON ------------------------------------------------------------------ */

/* The diagnostics of s as objects of the array being written; with
 * errors_only the warnings are left out (counted by the first session). */
static void json_diagnostics(rq_jsonw *w, const rq_session *s, int errors_only, size_t *nerr, size_t *nwarn)
{
    size_t n = rq_session_diagnostic_count(s);
    for (size_t i = 0; i < n; i++) {
        rq_diagnostic d;
        if (rq_session_diagnostic(s, i, &d) != 0) continue;
        if (errors_only && d.severity != RQ_SEV_ERROR) continue;
        if (d.severity == RQ_SEV_ERROR) ++*nerr;
        else ++*nwarn;
        rq_jsonw_obj_begin(w);
        rq_jsonw_kstr(w, "severity", d.severity == RQ_SEV_ERROR ? "error" : "warning");
        rq_jsonw_key(w, "file");
        if (d.file) rq_jsonw_str(w, d.file);
        else rq_jsonw_null(w);
        rq_jsonw_kint(w, "line", d.line);
        rq_jsonw_kint(w, "column", d.column);
        rq_jsonw_kint(w, "end_line", d.end_line);
        rq_jsonw_kint(w, "end_column", d.end_column);
        rq_jsonw_kstr(w, "code", d.code);
        rq_jsonw_kstr(w, "message", d.message);
        rq_jsonw_key(w, "setting");
        if (d.setting) rq_jsonw_str(w, d.setting);
        else rq_jsonw_null(w);
        char hint[160];
        rq_cli_flag_note(d.setting, hint, sizeof hint);
        /* "note: raise it with ...\n" -> "raise it with ..." */
        size_t hl = strlen(hint);
        if (hl && hint[hl - 1] == '\n') hint[--hl] = '\0';
        rq_jsonw_key(w, "hint");
        if (hint[0]) rq_jsonw_str(w, strncmp(hint, "note: ", 6) ? hint : hint + 6);
        else rq_jsonw_null(w);
        rq_jsonw_key(w, "notes");
        rq_jsonw_arr_begin(w, d.nnotes == 0);
        for (size_t k = 0; k < d.nnotes; k++) {
            rq_diagnostic_note nt;
            if (rq_session_diagnostic_note(s, i, k, &nt) != 0) continue;
            rq_jsonw_obj_begin(w);
            rq_jsonw_kstr(w, "message", nt.message);
            rq_jsonw_key(w, "file");
            if (nt.file) rq_jsonw_str(w, nt.file);
            else rq_jsonw_null(w);
            rq_jsonw_kint(w, "line", nt.line);
            rq_jsonw_kint(w, "column", nt.column);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_arr_end(w);
        rq_jsonw_obj_end(w);
    }
}

/* ---- the batch sections ----------------------------------------------------- */

/* Whether path is a clean study with batch sections to check again. */
static int has_batch(rq_session *s, const char *path)
{
    const char *kind = rq_document_kind(s, path);
    if (!kind || strcmp(kind, "study") != 0) return 0;
    return rq_document_has_key(s, path, "sweep") || rq_document_has_key(s, path, "population") ||
           rq_document_has_key(s, path, "optimize");
}

/* The batch validation of a clean study that has batch sections, in a
 * session of its own: it loads the study again, so only its errors count
 * (the warnings were the check's).  Returns the session (NULL when out of
 * memory) with *status 2 on an error, else 0. */
static rq_session *check_batch(const rq_cli_limits *lim, const char *path, int *status)
{
    rq_session *bs = rq_session_new();
    *status = 2;
    if (!bs) return NULL;
    rq_cli_limits_apply(lim, bs);
    rq_batch *b = NULL;
    if (rq_batch_load(bs, path, &b) == RQ_OK) {
        rq_batch_free(b);
        *status = 0;
    }
    return bs;
}

static void print_errors(const rq_session *bs)
{
    int color = rq_cli_color();
    for (size_t i = 0; i < rq_session_diagnostic_count(bs); i++) {
        rq_diagnostic d;
        if (rq_session_diagnostic(bs, i, &d) != 0 || d.severity != RQ_SEV_ERROR) continue;
        size_t n = rq_session_diagnostic_render(bs, i, NULL, 0, color);
        char *text = malloc(n + 1);
        if (!text) {
            fprintf(stderr, "rideq: out of memory\n");
            break;
        }
        rq_session_diagnostic_render(bs, i, text, n + 1, color);
        fputs(text, stderr);
        free(text);
    }
}

/* ---- the command -------------------------------------------------------------- */

/* --set PATH=VALUE on a study: registered on s before it loads */
static int apply_sets(rq_session *s, const char *file, const char **sets, int nset)
{
    int bad = 0;
    for (int k = 0; k < nset; k++) {
        double v;
        if (rq_session_set_override_arg(s, file, sets[k], &v) != RQ_OK) bad = 1;
    }
    return bad;
}

int rq_cmd_check(int argc, char **argv)
{
    static const rq_cli_opt opts[] = {
        RQ_CLI_OPT_HELP, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG}, {"set", RQ_CLI_K_SET, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    int nfiles = 0, json = 0, nset = 0;
    const char **sets = calloc((size_t)argc + 1, sizeof *sets);
    char **files = calloc((size_t)argc + 1, sizeof *files);
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    int status = 0, key;
    if (!sets || !files) {
        fprintf(stderr, "rideq: out of memory\n");
        status = 2;
        goto out;
    }
    while ((key = rq_cli_next(&p)) != RQ_CLI_END) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (used < 0 || key == RQ_CLI_ERROR) {
            status = 2;
            goto out;
        }
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&help); goto out;
        case RQ_CLI_K_JSON: json = 1; break;
        case RQ_CLI_K_SET: sets[nset++] = p.arg; break;
        default: files[nfiles++] = (char *)p.arg; break;
        }
    }
    if (nfiles == 0) {
        status = rq_cli_usage_error(usage, "check needs at least one FILE");
        goto out;
    }
    if (nset && nfiles > 1) {
        status = rq_cli_usage_error(usage, "--set applies to one study; check the others without it");
        goto out;
    }
    rq_jsonw w;
    size_t nerr = 0, nwarn = 0;
    int dropped = 0;
    if (json) {
        rq_jsonw_init(&w, stdout);
        rq_jsonw_obj_begin(&w);
        rq_jsonw_key(&w, "files");
        rq_jsonw_arr_begin(&w, 0);
    }
    for (int i = 0; i < nfiles; i++) {
        rq_session *s = rq_session_new();
        if (!s) {
            fprintf(stderr, "rideq: out of memory\n");
            status = 2;
            break;
        }
        rq_cli_limits_apply(&lim, s);
        int clean = apply_sets(s, files[i], sets, nset) == 0 && rq_check_file(s, files[i]) == RQ_OK &&
                    (!nset || rq_session_check_overrides(s) == 0);
        int st = rq_session_error_count(s) ? 2 : clean ? 0 : 2;
        const char *kind = st == 0 ? rq_document_kind(s, files[i]) : NULL;
        rq_session *bs = NULL;
        int bst = 0;
        if (st == 0 && has_batch(s, files[i])) bs = check_batch(&lim, files[i], &bst);
        if (st == 0 && bst) st = 2;
        if (json) {
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kstr(&w, "file", files[i]);
            rq_jsonw_key(&w, "kind");
            if (kind) rq_jsonw_str(&w, kind);
            else rq_jsonw_null(&w);
            rq_jsonw_kstr(&w, "status", st ? "error" : "ok");
            rq_jsonw_key(&w, "diagnostics");
            rq_jsonw_arr_begin(&w, 0);
            json_diagnostics(&w, s, 0, &nerr, &nwarn);
            if (bs) json_diagnostics(&w, bs, 1, &nerr, &nwarn);
            if (bst && bs && rq_session_error_count(bs) == 0) { /* a failure without a diagnostic */
                nerr++;
                rq_jsonw_obj_begin(&w);
                rq_jsonw_kstr(&w, "severity", "error");
                rq_jsonw_kstr(&w, "file", files[i]);
                rq_jsonw_kint(&w, "line", 0);
                rq_jsonw_kint(&w, "column", 0);
                rq_jsonw_kint(&w, "end_line", 0);
                rq_jsonw_kint(&w, "end_column", 0);
                rq_jsonw_kstr(&w, "code", "batch");
                rq_jsonw_kstr(&w, "message", rq_session_errmsg(bs));
                rq_jsonw_key(&w, "setting");
                rq_jsonw_null(&w);
                rq_jsonw_key(&w, "hint");
                rq_jsonw_null(&w);
                rq_jsonw_key(&w, "notes");
                rq_jsonw_arr_begin(&w, 1);
                rq_jsonw_arr_end(&w);
                rq_jsonw_obj_end(&w);
            }
            rq_jsonw_arr_end(&w);
            int dr = rq_session_diagnostics_dropped(s) + (bs ? rq_session_diagnostics_dropped(bs) : 0);
            rq_jsonw_kint(&w, "dropped", dr);
            dropped += dr;
            rq_jsonw_obj_end(&w);
        } else {
            rq_cli_finish(s);
            if (bs) print_errors(bs);
            if (bst && bs && rq_session_error_count(bs) == 0) fprintf(stderr, "rideq: %s\n", rq_session_errmsg(bs));
        }
        if (st > status) status = st;
        rq_session_free(bs);
        rq_session_free(s);
    }
    if (json) {
        rq_jsonw_arr_end(&w);
        rq_jsonw_kint(&w, "errors", (long long)nerr);
        rq_jsonw_kint(&w, "warnings", (long long)nwarn);
        rq_jsonw_kint(&w, "dropped", dropped);
        rq_jsonw_obj_end(&w);
        rq_jsonw_end(&w);
    }
out:
    free(sets);
    free(files);
    return status;
}
