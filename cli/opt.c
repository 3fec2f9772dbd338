/*
 * opt.c — the command line's option parser, GNU getopt_long's conventions
 * (the parser is ours so that an unknown option gets a "did you mean" and
 * the same messages in every command):
 *
 *   --name, --name=VALUE, --name VALUE     long options
 *   --na                                   any unambiguous prefix of a name
 *   -o VALUE, -oVALUE, -o=VALUE, -qv       short options, flags bundled
 *   --                                     everything after it is an operand
 *   -                                      an operand (standard input)
 *
 * Options and operands may come in any order.  A prefix shared by several
 * names is an error that lists them, unless every one of them is the same
 * option (an alias); an exact name always wins over a longer one.  The
 * help of every command has the same sections (rq_cli_print_help).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void rq_cli_parser_init(rq_cli_parser *p, int argc, char **argv, const rq_cli_opt *opts, const char *usage)
{
    memset(p, 0, sizeof *p);
    p->argc = argc;
    p->argv = argv;
    p->i = 1;
    p->opts = opts;
    p->usage = usage;
    const char *c = argv && argv[0] ? argv[0] : "rideq";
    if (strcmp(c, "rideq") != 0) snprintf(p->who, sizeof p->who, "rideq %s", c);
    else snprintf(p->who, sizeof p->who, "rideq");
}

static const char *cmd_name(const rq_cli_parser *p)
{
    return p->who;
}

/* "rideq CMD: message" + usage; RQ_CLI_ERROR */
static int fail(rq_cli_parser *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(rq_cli_parser *p, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s: ", cmd_name(p));
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n%s\n", p->usage);
    return RQ_CLI_ERROR;
}

/* Unknown long option: the nearest name of the table. */
static int unknown_long(rq_cli_parser *p, const char *word, size_t len)
{
    size_t n = 0;
    while (p->opts[n].name || p->opts[n].key) n++;
    const char **names = calloc(n + 1, sizeof *names);
    char *w = strndup(word, len);
    const char *best = NULL;
    if (names && w) {
        for (size_t k = 0; k < n; k++) names[k] = p->opts[k].name;
        best = rq_suggest(w, names, n);
    }
    fprintf(stderr, "%s: unknown option '--%s'\n", cmd_name(p), w ? w : word);
    if (best) fprintf(stderr, "%s: did you mean '--%s'?\n", cmd_name(p), best);
    fprintf(stderr, "%s\n", p->usage);
    free(names);
    free(w);
    return RQ_CLI_ERROR;
}

static int take_value(rq_cli_parser *p, const rq_cli_opt *o, const char *inline_value, const char *shown)
{
    p->name = o->name;
    snprintf(p->spelled, sizeof p->spelled, "%s", shown);
    if (inline_value) {
        if (o->arg == RQ_CLI_NOARG) return fail(p, "option '%s' takes no value", shown);
        p->arg = inline_value;
        return o->key;
    }
    if (o->arg == RQ_CLI_ARG) {
        if (p->i >= p->argc) return fail(p, "option '%s' needs a value", shown);
        p->arg = p->argv[p->i++];
        return o->key;
    }
    p->arg = NULL;
    return o->key;
}

static int long_option(rq_cli_parser *p, const char *a)
{
    const char *word = a + 2, *eq = strchr(word, '=');
    size_t len = eq ? (size_t)(eq - word) : strlen(word);
    const rq_cli_opt *hit = NULL;
    int nhits = 0, same = 1;
    for (const rq_cli_opt *o = p->opts; o->name || o->key; o++) {
        if (!o->name || strncmp(o->name, word, len) != 0) continue;
        if (strlen(o->name) == len) { /* exact */
            hit = o;
            nhits = 1;
            same = 1;
            break;
        }
        if (hit && hit->key != o->key) same = 0;
        if (!hit) hit = o;
        nhits++;
    }
    if (!hit) return unknown_long(p, word, len);
    if (nhits > 1 && !same) {
        fprintf(stderr, "%s: option '--%.*s' is ambiguous; it could be", cmd_name(p), (int)len, word);
        for (const rq_cli_opt *o = p->opts; o->name || o->key; o++)
            if (o->name && strncmp(o->name, word, len) == 0) fprintf(stderr, " '--%s'", o->name);
        fprintf(stderr, "\n%s\n", p->usage);
        return RQ_CLI_ERROR;
    }
    char shown[72];
    snprintf(shown, sizeof shown, "--%s", hit->name);
    return take_value(p, hit, eq ? eq + 1 : NULL, shown);
}

int rq_cli_next(rq_cli_parser *p)
{
    p->arg = NULL;
    p->name = NULL;
    if (p->cluster) { /* the rest of a bundle of short options: -qv */
        const char *c = p->cluster;
        p->cluster = NULL;
        return rq_cli_short(p, c);
    }
    if (p->i >= p->argc) return RQ_CLI_END;
    const char *a = p->argv[p->i++];
    if (p->operands_only || a[0] != '-' || a[1] == '\0') {
        p->arg = a;
        return RQ_CLI_OPERAND;
    }
    if (a[1] == '-' && a[2] == '\0') {
        p->operands_only = 1;
        return rq_cli_next(p);
    }
    if (a[1] == '-') return long_option(p, a);
    return rq_cli_short(p, a + 1);
}

int rq_cli_short(rq_cli_parser *p, const char *c)
{
    const rq_cli_opt *hit = NULL;
    for (const rq_cli_opt *o = p->opts; o->name || o->key; o++)
        if (o->key == (unsigned char)c[0] && o->key < 128) {
            hit = o;
            break;
        }
    char shown[4] = {'-', c[0], 0, 0};
    if (!hit) {
        /* "-jsno": a long option written with one dash? */
        if (c[1]) {
            for (const rq_cli_opt *o = p->opts; o->name || o->key; o++)
                if (o->name && !strcmp(o->name, c)) {
                    fprintf(stderr, "%s: unknown option '-%s'\n%s: did you mean '--%s'?\n%s\n",
                            cmd_name(p), c, cmd_name(p), o->name, p->usage);
                    return RQ_CLI_ERROR;
                }
        }
        return fail(p, "unknown option '%s'", shown);
    }
    if (hit->arg == RQ_CLI_NOARG) {
        if (c[1] == '=') return fail(p, "option '%s' takes no value", shown);
        if (c[1]) p->cluster = c + 1;
        return take_value(p, hit, NULL, shown);
    }
    if (c[1]) return take_value(p, hit, c[1] == '=' ? c + 2 : c + 1, shown);
    return take_value(p, hit, NULL, shown);
}

int rq_cli_bad_value(const rq_cli_parser *p, const char *what, const char *value, const char *const *cands,
                     size_t ncands)
{
    const char *cmd = p->who;
    fprintf(stderr, "%s: %s%s'%s'", cmd, what, *what ? " " : "", value);
    const char *best = rq_suggest(value, cands, ncands);
    if (ncands) {
        fprintf(stderr, " (one of");
        for (size_t k = 0; k < ncands && k < 24; k++) fprintf(stderr, "%s %s", k ? "," : "", cands[k]);
        fprintf(stderr, "%s)", ncands > 24 ? ", ..." : "");
    }
    fprintf(stderr, "\n");
    if (best) fprintf(stderr, "%s: did you mean '%s'?\n", cmd, best);
    fprintf(stderr, "%s\n", p->usage);
    return 2;
}

void rq_cli_print_help(const rq_cli_help *h)
{
    printf("%s\n\n%s\n", h->usage, h->description);
    if (h->options && *h->options) printf("\noptions:\n%s", h->options);
    if (h->limits) printf("\n%s", rq_cli_limits_help);
    printf("\nexit status:\n%s", h->exit_status ? h->exit_status : rq_cli_exit_status_help);
    if (h->examples && *h->examples) printf("\nexamples:\n%s", h->examples);
}

const char rq_cli_exit_status_help[] =
    "  0  success (warnings may have been printed)\n"
    "  1  a run that could not produce trustworthy numbers, or a write failure\n"
    "  2  bad input or usage\n";
