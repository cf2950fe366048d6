/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* png_deflate.c - see png_deflate.h.  The format is RFC 1951: blocks of tokens
 * (literal bytes, and matches of 3-258 bytes at a distance of 1-32768), each
 * block with a header that gives its Huffman code lengths. */
#include "png_deflate.h"

#include <libdeflate.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

enum {
    N_LITLEN = 286, /* 0-255 literals, 256 end of block, 257-285 lengths */
    N_DIST = 30,
    N_CLEN = 19, /* the code-length alphabet */
    MAX_BITS = 15,
    MAX_CLEN_BITS = 7,
    MIN_MATCH = 3,
    MAX_MATCH = 258,
    MAX_DIST = 32768,
    BLOCK_TOKENS = 1 << 16,
    END_OF_BLOCK = 256,
    HISTORY_ROWS = 2,      /* the farthest candidate is two rows up */
    STRIP_BYTES = 1 << 17, /* a strip of rows, converted then compressed, in cache */
};

static const uint16_t len_base[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                      15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                      67, 83, 99, 115, 131, 163, 195, 227, 258};
static const uint8_t len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t dist_base[30] = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const uint8_t dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                       6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
/* the order the code-length code's lengths are sent in */
static const uint8_t clen_order[N_CLEN] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                           11, 4,  12, 3, 13, 2, 14, 1, 15};

/* --- the bits, least significant first ----------------------------------------- */

struct bits {
    unsigned char *out, *end;
    uint64_t buf;
    unsigned n; /* bits in buf, under 32 between calls */
    bool full;  /* out ran out: the result is thrown away */
};

static void put(struct bits *b, uint32_t v, unsigned nbits)
{
    b->buf |= (uint64_t)v << b->n;
    b->n += nbits;
    if (b->n < 32)
        return;
    if (b->end - b->out < 4) {
        b->full = true;
        b->out = b->end;
    } else {
        for (int k = 0; k < 4; k++)
            b->out[k] = (unsigned char)(b->buf >> (8 * k));
        b->out += 4;
    }
    b->buf >>= 32;
    b->n -= 32;
}

/* To the next byte boundary, every whole byte written out. */
static void align(struct bits *b)
{
    put(b, 0, (8 - b->n % 8) % 8);
    while (b->n) {
        if (b->out == b->end) {
            b->full = true;
            return;
        }
        *b->out++ = (unsigned char)b->buf;
        b->buf >>= 8;
        b->n -= 8;
    }
}

/* --- Huffman codes --------------------------------------------------------------- */

struct sym {
    uint32_t count;
    uint16_t sym;
};

static int by_count(const void *a, const void *b)
{
    const struct sym *x = a, *y = b;
    if (x->count != y->count)
        return x->count < y->count ? -1 : 1;
    return x->sym < y->sym ? -1 : x->sym > y->sym;
}

/* Huffman code lengths of the m symbols s (sorted by count), the longest returned:
 * two queues, the leaves and the merged nodes, whose weights come in order. */
static int huffman_depths(const struct sym *s, int m, uint8_t *len)
{
    uint64_t w[2 * N_LITLEN];
    int parent[2 * N_LITLEN];
    uint8_t depth[2 * N_LITLEN];
    for (int k = 0; k < m; k++)
        w[k] = s[k].count;
    int leaf = 0, node = m, next = m;
    for (int k = 0; k < m - 1; k++, next++) {
        int pick[2];
        for (int t = 0; t < 2; t++)
            pick[t] = leaf < m && (node >= next || w[leaf] <= w[node]) ? leaf++ : node++;
        w[next] = w[pick[0]] + w[pick[1]];
        parent[pick[0]] = parent[pick[1]] = next;
    }
    int longest = 0;
    depth[next - 1] = 0;
    for (int k = next - 2; k >= 0; k--) {
        depth[k] = (uint8_t)(depth[parent[k]] + 1);
        if (k < m) {
            len[s[k].sym] = depth[k];
            longest = depth[k] > longest ? depth[k] : longest;
        }
    }
    return longest;
}

/* Code lengths for the n counts, none over limit: a Huffman code, its counts
 * halved (none to 0) until it fits.  A count of 0 gives no code.  There are two
 * symbols at least (the callers see to it), so the code is complete. */
static void code_lengths(const uint32_t *count, int n, int limit, uint8_t *len)
{
    struct sym s[N_LITLEN];
    int m = 0;
    memset(len, 0, (size_t)n);
    for (int k = 0; k < n; k++)
        if (count[k])
            s[m++] = (struct sym){count[k], (uint16_t)k};
    for (;;) {
        qsort(s, (size_t)m, sizeof s[0], by_count);
        if (huffman_depths(s, m, len) <= limit)
            return;
        for (int k = 0; k < m; k++)
            s[k].count = (s[k].count + 1) / 2;
    }
}

/* The canonical codes of RFC 1951 3.2.2, bit-reversed for sending low bit first. */
static void canonical(const uint8_t *len, int n, uint16_t *code)
{
    uint16_t count[MAX_BITS + 1] = {0}, next[MAX_BITS + 1];
    for (int k = 0; k < n; k++)
        count[len[k]]++;
    count[0] = 0;
    uint16_t c = 0;
    for (int b = 1; b <= MAX_BITS; b++) {
        c = (uint16_t)((c + count[b - 1]) << 1);
        next[b] = c;
    }
    for (int k = 0; k < n; k++) {
        if (!len[k])
            continue;
        uint16_t v = next[len[k]]++, r = 0;
        for (int b = 0; b < len[k]; b++)
            r = (uint16_t)(r << 1 | ((v >> b) & 1));
        code[k] = r;
    }
}

/* --- a block ----------------------------------------------------------------------- */

/* The distances tried, in order: the pixel to the left, the one above, those
 * above-left and above-right, and two rows up; the last three only where the first
 * two give a short repeat. */
enum { N_CAND = 5, SHORT = 16 };

/* A token: a literal byte (below 256), or MATCH | length << 3 | the distance's
 * number among the candidates. */
#define MATCH 0x80000000u

struct coder {
    uint32_t lit[N_LITLEN], dist[N_DIST];
    uint8_t lit_len[N_LITLEN], dist_len[N_DIST];
    uint16_t lit_code[N_LITLEN], dist_code[N_DIST];
    uint8_t len_sym[MAX_MATCH + 1]; /* length -> its symbol - 257 */
    int dsym[N_CAND];               /* the candidates' distances and their symbols */
    size_t dval[N_CAND];
    uint32_t tokens[BLOCK_TOKENS];
    size_t ntokens;
};

static int dist_symbol(size_t d)
{
    int s = 0;
    while (s + 1 < N_DIST && dist_base[s + 1] <= d)
        s++;
    return s;
}

/* The header of a dynamic block and its size in bits with the tokens (*bits). */
struct header {
    int hlit, hdist, hclen;
    uint8_t syms[N_LITLEN + N_DIST]; /* code-length symbols, with their extra value */
    uint8_t extra[N_LITLEN + N_DIST];
    int nsyms;
    uint32_t clen_count[N_CLEN];
    uint8_t clen_len[N_CLEN];
    uint16_t clen_code[N_CLEN];
};

static void clen_put(struct header *h, int sym, int extra)
{
    h->syms[h->nsyms] = (uint8_t)sym;
    h->extra[h->nsyms++] = (uint8_t)extra;
    h->clen_count[sym]++;
}

/* The lengths of both codes as code-length symbols (RFC 1951 3.2.7): 16 repeats
 * the previous length 3-6 times, 17 and 18 give 3-10 and 11-138 zeros. */
static void clen_runs(struct header *h, const uint8_t *all, int n)
{
    for (int i = 0; i < n;) {
        int v = all[i], run = 1;
        while (i + run < n && all[i + run] == v)
            run++;
        i += run;
        if (v == 0) {
            for (; run >= 11; run -= run < 138 ? run : 138)
                clen_put(h, 18, (run < 138 ? run : 138) - 11);
            if (run >= 3) {
                clen_put(h, 17, run - 3);
                run = 0;
            }
        } else {
            clen_put(h, v, 0);
            for (run--; run >= 3; run -= run < 6 ? run : 6)
                clen_put(h, 16, (run < 6 ? run : 6) - 3);
        }
        for (; run > 0; run--)
            clen_put(h, v, 0);
    }
}

/* At least two symbols with a code (the second one unused), so that every code is
 * complete, as every inflate accepts. */
static void two_at_least(uint32_t *count, int n)
{
    int used = 0;
    for (int k = 0; k < n; k++)
        used += count[k] != 0;
    for (int k = 0; used < 2 && k < n; k++)
        if (!count[k]) {
            count[k] = 1;
            used++;
        }
}

/* The codes of the block's tokens; its size as a dynamic block, in bits. */
static uint64_t make_codes(struct coder *c, struct header *h)
{
    c->lit[END_OF_BLOCK]++;
    two_at_least(c->lit, N_LITLEN);
    two_at_least(c->dist, N_DIST);
    code_lengths(c->lit, N_LITLEN, MAX_BITS, c->lit_len);
    code_lengths(c->dist, N_DIST, MAX_BITS, c->dist_len);
    canonical(c->lit_len, N_LITLEN, c->lit_code);
    canonical(c->dist_len, N_DIST, c->dist_code);

    h->hlit = N_LITLEN;
    while (h->hlit > 257 && !c->lit_len[h->hlit - 1])
        h->hlit--;
    h->hdist = N_DIST;
    while (h->hdist > 1 && !c->dist_len[h->hdist - 1])
        h->hdist--;
    uint8_t all[N_LITLEN + N_DIST];
    memcpy(all, c->lit_len, (size_t)h->hlit);
    memcpy(all + h->hlit, c->dist_len, (size_t)h->hdist);
    h->nsyms = 0;
    memset(h->clen_count, 0, sizeof h->clen_count);
    clen_runs(h, all, h->hlit + h->hdist);
    two_at_least(h->clen_count, N_CLEN);
    code_lengths(h->clen_count, N_CLEN, MAX_CLEN_BITS, h->clen_len);
    canonical(h->clen_len, N_CLEN, h->clen_code);
    h->hclen = N_CLEN;
    while (h->hclen > 4 && !h->clen_len[clen_order[h->hclen - 1]])
        h->hclen--;

    uint64_t bits = 3 + 5 + 5 + 4 + 3 * (uint64_t)h->hclen;
    for (int k = 0; k < h->nsyms; k++)
        bits += h->clen_len[h->syms[k]] + (h->syms[k] == 16   ? 2
                                           : h->syms[k] == 17 ? 3
                                           : h->syms[k] == 18 ? 7
                                                              : 0);
    for (int k = 0; k < N_LITLEN; k++)
        bits += (uint64_t)c->lit[k] * (c->lit_len[k] + (k > END_OF_BLOCK ? len_extra[k - 257] : 0));
    for (int k = 0; k < N_DIST; k++)
        bits += (uint64_t)c->dist[k] * (c->dist_len[k] + dist_extra[k]);
    return bits;
}

static void write_header(struct bits *b, const struct header *h, bool final)
{
    put(b, final, 1);
    put(b, 2, 2); /* dynamic Huffman codes */
    put(b, (uint32_t)(h->hlit - 257), 5);
    put(b, (uint32_t)(h->hdist - 1), 5);
    put(b, (uint32_t)(h->hclen - 4), 4);
    for (int k = 0; k < h->hclen; k++)
        put(b, h->clen_len[clen_order[k]], 3);
    static const uint8_t extra_bits[N_CLEN] = {[16] = 2, [17] = 3, [18] = 7};
    for (int k = 0; k < h->nsyms; k++) {
        int s = h->syms[k];
        put(b, h->clen_code[s], h->clen_len[s]);
        if (extra_bits[s])
            put(b, h->extra[k], extra_bits[s]);
    }
}

static void write_tokens(struct bits *b, const struct coder *c)
{
    for (size_t k = 0; k < c->ntokens; k++) {
        uint32_t t = c->tokens[k];
        if (!(t & MATCH)) {
            put(b, c->lit_code[t], c->lit_len[t]);
            continue;
        }
        unsigned len = (t >> 3) & 0x1ff, ls = c->len_sym[len], ll = c->lit_len[257 + ls];
        int which = (int)(t & 7), ds = c->dsym[which];
        /* a code and its extra bits in one go: 15 + 5 and 15 + 13 bits at most */
        put(b, c->lit_code[257 + ls] | (uint32_t)(len - len_base[ls]) << ll, ll + len_extra[ls]);
        put(b, c->dist_code[ds] | (uint32_t)(c->dval[which] - dist_base[ds]) << c->dist_len[ds],
            (unsigned)c->dist_len[ds] + dist_extra[ds]);
    }
    put(b, c->lit_code[END_OF_BLOCK], c->lit_len[END_OF_BLOCK]);
}

/* --- finding the repeats --------------------------------------------------------------- */

/* How many bytes from a and b on are equal, up to max: sixteen at a time where
 * SSE2 is (every x86-64), else eight. */
static size_t same(const unsigned char *a, const unsigned char *b, size_t max)
{
    size_t n = 0;
#ifdef __SSE2__
    for (; n + 16 <= max; n += 16) {
        __m128i x = _mm_loadu_si128((const __m128i *)(const void *)(a + n));
        __m128i y = _mm_loadu_si128((const __m128i *)(const void *)(b + n));
        unsigned diff = ~(unsigned)_mm_movemask_epi8(_mm_cmpeq_epi8(x, y)) & 0xffffu;
        if (diff)
            return n + (size_t)__builtin_ctz(diff);
    }
#endif
    for (; n + 8 <= max; n += 8) {
        uint64_t x, y;
        memcpy(&x, a + n, 8);
        memcpy(&y, b + n, 8);
        if (x != y) {
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
            return n + (size_t)(__builtin_ctzll(x ^ y) >> 3);
#else
            return n + (size_t)(__builtin_clzll(x ^ y) >> 3);
#endif
        }
    }
    while (n < max && a[n] == b[n])
        n++;
    return n;
}

/* Tokens for w[*pos..n) until the block is full, with the back bytes before w as
 * history; the counts made as they go. */
static void tokenize(struct coder *c, const unsigned char *w, size_t back, size_t n, size_t *pos)
{
    size_t i = *pos, nt = c->ntokens;
    while (i < n && nt < BLOCK_TOKENS) {
        size_t max = n - i < MAX_MATCH ? n - i : MAX_MATCH, m = 0;
        int which = 0;
        for (int k = 0; k < N_CAND && m < max && (k < 2 || m < SHORT); k++) {
            size_t d = c->dval[k];
            /* to beat m it must match at m too: most candidates fail at that byte */
            if (!d || d > back + i || w[i + m] != w[i + m - d])
                continue;
            size_t l = same(w + i, w + i - d, max);
            if (l > m) {
                m = l;
                which = k;
            }
        }
        if (m >= MIN_MATCH) {
            c->tokens[nt++] = MATCH | (uint32_t)m << 3 | (uint32_t)which;
            c->lit[257 + c->len_sym[m]]++;
            c->dist[c->dsym[which]]++;
            i += m;
        } else {
            c->tokens[nt++] = w[i];
            c->lit[w[i]]++;
            i++;
        }
    }
    c->ntokens = nt;
    *pos = i;
}

/* The fixed codes of RFC 1951 3.2.6: literals 0-143 in 8 bits, 144-255 in 9,
 * 256-279 in 7 and 280-287 in 8 (286 and 287 are never sent, but take their place
 * in the code); distances in 5. */
enum { N_FIXED_LITLEN = 288 };
static uint8_t fixed_lit_len[N_FIXED_LITLEN], fixed_dist_len[N_DIST];
static uint16_t fixed_lit_code[N_FIXED_LITLEN], fixed_dist_code[N_DIST];

static void fixed_codes(void)
{
    if (fixed_lit_len[0])
        return;
    for (int k = 0; k < N_FIXED_LITLEN; k++)
        fixed_lit_len[k] = k < 144 ? 8 : k < 256 ? 9 : k < 280 ? 7 : 8;
    memset(fixed_dist_len, 5, sizeof fixed_dist_len);
    canonical(fixed_lit_len, N_FIXED_LITLEN, fixed_lit_code);
    canonical(fixed_dist_len, N_DIST, fixed_dist_code);
}

/* The tokens so far as one block, with the fixed codes when they are smaller. */
static void flush_block(struct coder *c, struct bits *b, bool final)
{
    fixed_codes();
    uint64_t fixed = 3 + fixed_lit_len[END_OF_BLOCK];
    for (int k = 0; k < N_LITLEN; k++)
        fixed +=
            (uint64_t)c->lit[k] * (fixed_lit_len[k] + (k > END_OF_BLOCK ? len_extra[k - 257] : 0));
    for (int k = 0; k < N_DIST; k++)
        fixed += (uint64_t)c->dist[k] * (5u + dist_extra[k]);
    struct header h;
    if (make_codes(c, &h) <= fixed) {
        write_header(b, &h, final);
    } else {
        put(b, final, 1);
        put(b, 1, 2); /* fixed Huffman codes */
        memcpy(c->lit_len, fixed_lit_len, sizeof c->lit_len);
        memcpy(c->lit_code, fixed_lit_code, sizeof c->lit_code);
        memcpy(c->dist_len, fixed_dist_len, sizeof c->dist_len);
        memcpy(c->dist_code, fixed_dist_code, sizeof c->dist_code);
    }
    write_tokens(b, c);
    c->ntokens = 0;
    memset(c->lit, 0, sizeof c->lit);
    memset(c->dist, 0, sizeof c->dist);
}

/* w[0..n), the back bytes before w as history, into blocks of BLOCK_TOKENS. */
static void compress_window(struct coder *c, struct bits *b, const unsigned char *w, size_t back,
                            size_t n)
{
    for (size_t pos = 0; pos < n && !b->full;) {
        tokenize(c, w, back, n, &pos);
        if (c->ntokens == BLOCK_TOKENS)
            flush_block(c, b, false);
    }
}

/* The most n bytes take: fixed codes, chosen when smaller, give a byte 9 bits at
 * most (a match of 3 bytes takes 7 + 5 + 13 = 25 bits at most), and each of the
 * blocks (one per BLOCK_TOKENS tokens, so bytes) 3 bits and an end code of 7. */
static size_t bound(size_t n)
{
    return n + n / 8 + 2 * (n / BLOCK_TOKENS + 1) + 2 + 1 + 4;
}

size_t png_deflate_bound(size_t len)
{
    return bound(len);
}

/* Kept for the next image of the process: the coder (its token buffer is 256 KiB)
 * and the strip buffer. */
static struct coder *coder;
static unsigned char *strip_buf;
static size_t strip_cap;

__attribute__((destructor)) static void png_deflate_release(void)
{
    free(coder);
    free(strip_buf);
    coder = NULL;
    strip_buf = NULL;
    strip_cap = 0;
}

static struct coder *coder_for(size_t row, size_t bpp)
{
    struct coder *c = coder;
    if (!c && !(c = coder = malloc(sizeof *c)))
        return NULL;
    c->ntokens = 0;
    memset(c->lit, 0, sizeof c->lit);
    memset(c->dist, 0, sizeof c->dist);
    for (int s = 0; s < 29; s++)
        for (unsigned l = len_base[s]; l < (s < 28 ? len_base[s + 1] : MAX_MATCH + 1u); l++)
            c->len_sym[l] = (uint8_t)s;
    size_t d[N_CAND] = {bpp, row, row > bpp ? row - bpp : 0, row + bpp, 2 * row};
    for (int k = 0; k < N_CAND; k++) {
        c->dval[k] = d[k] && d[k] <= MAX_DIST && (k == 0 || row) && (k < 2 || bpp) ? d[k] : 0;
        c->dsym[k] = dist_symbol(c->dval[k] ? c->dval[k] : 1);
    }
    return c;
}

/* The zlib header and a bit writer for what follows it (the Adler-32 kept room for). */
static bool start(struct bits *b, unsigned char *out, size_t cap)
{
    if (cap < 2 + 1 + 4)
        return false;
    out[0] = 0x78; /* deflate, 32 KiB window */
    out[1] = 0x01; /* the fastest level; (0x78 * 256 + 0x01) % 31 == 0 */
    *b = (struct bits){out + 2, out + cap - 4, 0, 0, false};
    return true;
}

static size_t finish(struct bits *b, uint32_t adler, const unsigned char *out)
{
    align(b);
    if (b->full)
        return 0;
    for (int k = 0; k < 4; k++)
        b->out[k] = (unsigned char)(adler >> (24 - 8 * k));
    return (size_t)(b->out + 4 - out);
}

size_t png_deflate(const unsigned char *in, size_t len, size_t row, size_t bpp, unsigned char *out,
                   size_t cap)
{
    struct coder *c = coder_for(row, bpp);
    struct bits b;
    if (!c || !start(&b, out, cap))
        return 0;
    compress_window(c, &b, in, 0, len);
    flush_block(c, &b, true);
    return finish(&b, libdeflate_adler32(1, in, len), out);
}

/* Rows per strip: about STRIP_BYTES, one at least. */
static size_t strip_rows(size_t row)
{
    return row < STRIP_BYTES ? STRIP_BYTES / row : 1;
}

size_t png_deflate_rows_bound(size_t row, size_t nrows)
{
    return bound(row * nrows);
}

size_t png_deflate_rows(size_t row, size_t nrows, size_t bpp, png_row_fn fill, void *ctx,
                        unsigned char *out, size_t cap)
{
    if (row == 0 || nrows > SIZE_MAX / row)
        return 0;
    size_t k = strip_rows(row), hist = HISTORY_ROWS * row, need = hist + k * row;
    if (need / row != HISTORY_ROWS + k)
        return 0;
    if (need > strip_cap) {
        unsigned char *nb = malloc(need);
        if (!nb)
            return 0;
        free(strip_buf);
        strip_buf = nb;
        strip_cap = need;
    }
    unsigned char *buf = strip_buf;
    struct coder *c = coder_for(row, bpp);
    struct bits b;
    if (!c || !start(&b, out, cap))
        return 0;
    uint32_t adler = 1;
    size_t back = 0; /* history bytes before the strip: none before the first */
    for (size_t y = 0; y < nrows && !b.full; y += k) {
        size_t rows = nrows - y < k ? nrows - y : k;
        unsigned char *w = buf + hist;
        for (size_t r = 0; r < rows; r++)
            if (!fill(ctx, y + r, w + r * row))
                return 0;
        compress_window(c, &b, w, back, rows * row);
        adler = libdeflate_adler32(adler, w, rows * row);
        /* the last rows are the next strip's history */
        back = rows >= HISTORY_ROWS ? hist : back + rows * row < hist ? back + rows * row : hist;
        memmove(buf + hist - back, w + rows * row - back, back);
    }
    flush_block(c, &b, true);
    return finish(&b, adler, out);
}
