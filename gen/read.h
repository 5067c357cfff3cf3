/*
 * read.h: the reader's own header, shared by read.c (the tokens, names, expressions and the
 * model's statements) and read_event.c (the statements of the ground and the events).
 *
 * Requires: eomgen.h.  Produces: the parser's state and the helpers both files read with;
 * nothing outside the reader includes it.
 */
#ifndef READ_H
#define READ_H

#include "eomgen.h"

#define MAX_FILE (16u << 20)    /* bytes of a model file, checked while reading it */
#define MAX_LINE (4 << 20)      /* bytes of one line, comments included */
#define MAX_NAMES 100000        /* declared names of all kinds */
#define MAX_IDENT 60            /* characters of a name (and of the edit distance's row) */
#define SHOW_TOKEN 40           /* characters of a token quoted in a message */
#define SHOW_NAME 20            /* characters quoted of a name that is too long */
#define READ_CHUNK 65536        /* bytes read at a time, so the size limit comes before memory */

/* Two depth limits, for two different things.  MAX_DEPTH bounds the nesting of one expression's
 * text (parentheses, signs, powers): it is the reader's own recursion, five C frames a level, and
 * what a person writes.  EX_MAX_DEPTH bounds the depth of the DAG an expression becomes once lets
 * and body fields are substituted: lets compose, so it is larger, and it is what the phases after
 * the reader recurse over (on the stack main sizes for it). */
#define MAX_DEPTH 200

typedef enum { TK_IDENT, TK_NUM, TK_PUNCT, TK_NL, TK_EOF } TokKind;

typedef struct {
	TokKind kind;
	const char *s;
	int len;
	Loc loc;
} Tok;

typedef enum { N_COORD, N_PARAM, N_INPUT, N_LET, N_BODY, N_POINT } NameKind;

/* A value of an expression: a scalar (n 1), a vector (n 3) or a rotation (n 9, row-major). */
typedef struct {
	int n;
	Node *v[9];
} Val;

typedef struct {
	const char *name;
	NameKind kind;
	int index;          /* symbol, or body index */
	Node *node;         /* N_LET of a scalar */
	Val *val;           /* N_LET of a vector or a rotation (node NULL) */
	Loc loc;
	int next;           /* the next name with the same hash, + 1; 0 ends the chain */
} Name;

typedef struct {
	Model *m;
	Tok *toks;
	int ntok, pos;
	Name *names;
	int nnames, capnames;
	int dot_ok;         /* dot() allowed in the expression being read */
	int dim;            /* 2, or 3: a line of the file gives a body or point z, pos or R */
	int *tsym;          /* the time's symbol (-1 until its first use); NULL: no time here */
	int depth;
	int cur_body;       /* index of the body whose field lines may follow, or -1 */
	int cur_point;      /* index of the point whose field lines may follow, or -1 */
	int cur_event;      /* index of the event whose impact and set lines may follow, or -1 */
	const char *defining;   /* the name a let line is defining */
	int capq, capp, capu, capb, capf, capk, capc, cape;
	int capv, caprl, capr;  /* read_velocity.c: vcons, rolling, qd_init */
	uint32_t *seen, capseen, stamp;     /* symbol_of_class: a stamp per node */
	Node **stack;
	size_t capstack;
	/* whether a word is the language's and may not be a name: read.c's table `words`, above
	 * read_expr.c, which checks names */
	int (*is_keyword)(const char *s, int len);
	const char *text;   /* what is read, for the tokens' messages; NULL: "the model file" */
} Parser;

/* The symbols of a quantity fixed during a motion may not include these. */
#define CONSTANT_IN_MOTION (1u << SYM_Q | 1u << SYM_QD | 1u << SYM_U)

/* ---- read_expr.c: the arrays the reader grows ---- */
/* a (n entries of size bytes, room for *cap) with room for one more: itself, or a copy in the
 * arena with twice the room (first entries the first time). */
void *rd_grow(void *a, int n, int *cap, int first, size_t size);

/* ---- read_expr.c: tokens ---- */
void rd_tokenize(Parser *ps);
int rd_clip(int len, int max);
Tok *rd_peek(Parser *ps);
Tok *rd_next(Parser *ps);
int rd_is_punct(const Tok *t, char c);
int rd_is_word(const Tok *t, const char *w);
const char *rd_describe(const Tok *t);
void rd_expect(Parser *ps, char c);
void rd_expect_eol(Parser *ps);

/* ---- read_expr.c: names and expressions ---- */
int rd_edit_distance(const char *a, int la, const char *b, int lb);
Name *rd_declare(Parser *ps, const Tok *t, NameKind kind, const char *what);
int rd_later_body(Parser *ps, const Tok *t);
double rd_constant_value(Parser *ps, Node *e, Loc loc);
void rd_check_identifier(Parser *ps, const Tok *t, const char *what);
Name *rd_lookup(Parser *ps, const char *s, int len);
NORETURN void rd_unknown(Parser *ps, const Tok *t, const char *what, int kind);
Node *rd_number(const Tok *t);
int rd_coordinate(Parser *ps, Tok *t);
/* An expression and where it starts; dot() read when dot_ok.  rd_expr_at's is a scalar (a
 * vector or rotation is an error at loc), rd_value_at's of any type. */
Node *rd_expr_at(Parser *ps, Loc *loc, int dot_ok);
Val rd_value_at(Parser *ps, Loc *loc, int dot_ok);
const char *rd_type_name(int n);
/* The index of a function of vectors and rotations (rotx, roty, rotz, rot, cross), or -1. */
int rd_spatial_fn(const char *s, int len);    /* "a scalar", "a vector", "a rotation" */
/* An error at loc when e has a symbol of a class in forbidden: what it is, and why. */
void rd_restrict_to(Parser *ps, Node *e, Loc loc, unsigned forbidden, const char *what,
                    const char *why);
void rd_no_sign(Parser *ps, Node *e, Loc loc, const char *what);

/* ---- read_event.c: the ground and the events ---- */
void rd_ground_line(Parser *ps, Tok *t);
void rd_event_line(Parser *ps, Tok *t);
void rd_impact_line(Parser *ps, Tok *t);
void rd_set_line(Parser *ps, Tok *t);
void rd_finish_events(Model *m);

/* ---- read_velocity.c: velocity constraints, rollings, initial rates ---- */
/* A constraint name (ct) not yet used by a constraint or a rolling, or an error. */
void rd_check_constraint_name(Parser *ps, const Tok *ct);
/* The rest of a constraint line whose name ct is followed by the word velocity. */
void rd_velocity_constraint(Parser *ps, Tok *ct);
void rd_rolling_line(Parser *ps, Tok *t);
void rd_velocities_line(Parser *ps, Tok *t);
/* After rd_finish_events (the ground known): each rolling's constraints; qd_init nq long. */
void rd_finish_velocity(Parser *ps);

#endif
