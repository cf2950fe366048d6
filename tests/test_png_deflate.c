/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_png_deflate.c - the PNG compressor (figures/png_deflate.h): whatever goes in
 * comes back byte for byte through two inflaters written by others, zlib's and
 * libdeflate's, from both entries (one buffer, and rows through a callback in
 * strips); the output stays within the bound; a buffer too small gives 0 and is
 * not written past; both kinds of block (fixed and dynamic codes) are used; and on
 * line art it compresses about as well as libdeflate's fastest level. */
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <libdeflate.h>
#include <zlib.h>

#include "png_deflate.h"

/* --- inputs --------------------------------------------------------------------------- */

static unsigned rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return *s >> 16;
}

/* Scanlines of line art: h rows of 1 + w * bpp bytes (filter byte 0), white with
 * antialiased lines at odd angles, a grey fill and a few rows repeated. */
static unsigned char *line_art(int w, int h, int bpp, size_t *len)
{
    size_t row = 1 + (size_t)w * (size_t)bpp;
    unsigned char *p = malloc(row * (size_t)h);
    *len = row * (size_t)h;
    for (int y = 0; y < h; y++) {
        unsigned char *r = p + row * (size_t)y;
        r[0] = 0;
        for (int x = 0; x < w; x++) {
            double d1 = (double)(x - 3 * y / 2) / 2.0, d2 = (double)(x + y - w / 2) / 1.5;
            double ink = 0;
            if (d1 > -1 && d1 < 1)
                ink = 1 - (d1 < 0 ? -d1 : d1);
            if (d2 > -1 && d2 < 1)
                ink += 1 - (d2 < 0 ? -d2 : d2);
            int v = ink > 1 ? 0 : (int)(255 * (1 - ink));
            if (x > w / 2 && y > h / 2 && v == 255)
                v = 217; /* a fill */
            for (int c = 0; c < bpp; c++)
                r[1 + x * bpp + c] = (unsigned char)(c == 1 && v < 255 ? v / 2 : v);
        }
    }
    return p;
}

static unsigned char *noise(size_t len, unsigned seed)
{
    unsigned char *p = malloc(len ? len : 1);
    for (size_t i = 0; i < len; i++)
        p[i] = (unsigned char)rnd(&seed);
    return p;
}

/* --- checks --------------------------------------------------------------------------- */

/* z decodes to in[0..len) through zlib and through libdeflate. */
static void decodes_to(const unsigned char *z, size_t zlen, const unsigned char *in, size_t len)
{
    unsigned char *back = malloc(len + 1);
    uLongf got = (uLongf)len + 1;
    assert_int_equal(uncompress(back, &got, z, (uLong)zlen), Z_OK);
    assert_int_equal(got, len);
    assert_memory_equal(back, in, len);

    struct libdeflate_decompressor *d = libdeflate_alloc_decompressor();
    size_t out = 0;
    memset(back, 0, len + 1);
    assert_int_equal(libdeflate_zlib_decompress(d, z, zlen, back, len + 1, &out),
                     LIBDEFLATE_SUCCESS);
    assert_int_equal(out, len);
    assert_memory_equal(back, in, len);
    libdeflate_free_decompressor(d);
    free(back);
}

struct rows {
    const unsigned char *in;
    size_t row;
    size_t asked; /* the next row fill is to be asked for */
    size_t stop;  /* fill fails at this row */
};

static bool fill(void *ctx, size_t y, unsigned char *dst)
{
    struct rows *r = ctx;
    assert_int_equal(y, r->asked); /* in order, each once */
    r->asked++;
    if (y == r->stop)
        return false;
    memcpy(dst, r->in + y * r->row, r->row);
    return true;
}

/* in (nrows rows of row bytes) compressed both ways, each decoded and within its
 * bound; the one-buffer output's length returned. */
static size_t round_trip(const unsigned char *in, size_t row, size_t nrows, size_t bpp)
{
    size_t len = row * nrows, cap = png_deflate_bound(len);
    unsigned char *z = malloc(cap);
    size_t zlen = png_deflate(in, len, row, bpp, z, cap);
    assert_true(zlen > 0 && zlen <= cap);
    decodes_to(z, zlen, in, len);
    free(z);

    if (row > 0) {
        cap = png_deflate_rows_bound(row, nrows);
        z = malloc(cap);
        struct rows r = {in, row, 0, SIZE_MAX};
        size_t zr = png_deflate_rows(row, nrows, bpp, fill, &r, z, cap);
        assert_true(zr > 0 && zr <= cap);
        assert_int_equal(r.asked, nrows);
        decodes_to(z, zr, in, len);
        free(z);
    }
    return zlen;
}

/* The type of the first block (1 fixed codes, 2 dynamic): bits 1-2 after the
 * two-byte zlib header. */
static int first_block_type(const unsigned char *in, size_t len, size_t row, size_t bpp)
{
    size_t cap = png_deflate_bound(len);
    unsigned char *z = malloc(cap);
    size_t zlen = png_deflate(in, len, row, bpp, z, cap);
    assert_true(zlen > 2);
    int type = (z[2] >> 1) & 3;
    free(z);
    return type;
}

/* --- tests ---------------------------------------------------------------------------- */

static void test_small_and_empty(void **state)
{
    (void)state;
    static const unsigned char one[1] = {7}, abc[3] = {'a', 'b', 'c'};
    round_trip(one, 0, 0, 0); /* empty */
    round_trip(one, 1, 1, 1);
    round_trip(abc, 3, 1, 1);
    round_trip(abc, 1, 3, 1);
    static const unsigned char same[300] = {0};
    round_trip(same, 300, 1, 1);
    round_trip(same, 10, 30, 3);
    round_trip(same, 1, 300, 0); /* no distance to the left: only the row above */
    round_trip(same, 0, 1, 1);   /* no row */
    /* rows of no bytes: refused, not divided by */
    unsigned char z[64];
    struct rows r = {same, 0, 0, SIZE_MAX};
    assert_int_equal(png_deflate_rows(0, 5, 1, fill, &r, z, sizeof z), 0);
    assert_int_equal(r.asked, 0);
}

static void test_line_art(void **state)
{
    (void)state;
    static const int sizes[][3] = {{1, 1, 1},     {2, 5, 1},    {300, 200, 1}, {301, 199, 3},
                                   {1000, 90, 3}, {64, 400, 1}, {1890, 60, 1}, {1654, 50, 3}};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        size_t len;
        int w = sizes[k][0], h = sizes[k][1], bpp = sizes[k][2];
        unsigned char *in = line_art(w, h, bpp, &len);
        round_trip(in, 1 + (size_t)w * (size_t)bpp, (size_t)h, (size_t)bpp);
        free(in);
    }
}

/* Rows longer than a strip (one row a strip) and longer than the farthest
 * distance deflate has (32768: no match with the row above then). */
static void test_long_rows(void **state)
{
    (void)state;
    size_t len;
    unsigned char *in = line_art(50000, 6, 3, &len); /* 150001-byte rows */
    round_trip(in, len / 6, 6, 3);
    free(in);
    in = line_art(20000, 8, 1, &len); /* 20001: within the window, several a strip */
    round_trip(in, len / 8, 8, 1);
    free(in);
}

/* Noise does not compress: many blocks of literals, none larger than its bound. */
static void test_noise(void **state)
{
    (void)state;
    size_t n = 300000; /* over four blocks' worth of literals */
    unsigned char *in = noise(n, 42);
    size_t z = round_trip(in, 1000, n / 1000, 3);
    assert_true(z <= png_deflate_bound(n));
    assert_true(z < n + n / 50); /* nothing to gain, and not 2 % lost */
    free(in);
    /* noise of few values, with runs: the dynamic codes earn their header */
    in = noise(n, 7);
    for (size_t i = 0; i < n; i++)
        in[i] = (unsigned char)(in[i] % 3 == 0 ? 255 : in[i] % 5);
    round_trip(in, 600, n / 600, 1);
    free(in);
}

static void test_both_block_types(void **state)
{
    (void)state;
    static const unsigned char abc[] = "a few bytes only";
    assert_int_equal(first_block_type(abc, sizeof abc, 0, 1), 1);
    size_t len;
    unsigned char *in = line_art(600, 300, 1, &len);
    assert_int_equal(first_block_type(in, len, 601, 1), 2);
    free(in);
}

/* A buffer that is too small: 0, and nothing written past its end. */
static void test_too_small(void **state)
{
    (void)state;
    size_t len;
    unsigned char *in = line_art(300, 100, 1, &len);
    size_t cap = png_deflate_bound(len);
    unsigned char *z = malloc(cap + 64);
    size_t need = png_deflate(in, len, 301, 1, z, cap);
    assert_true(need > 0);
    for (size_t small = 0; small < need; small += small < 16 ? 1 : 97) {
        memset(z, 0xa5, cap + 64);
        assert_int_equal(png_deflate(in, len, 301, 1, z, small), 0);
        for (size_t i = small; i < cap + 64; i++)
            assert_int_equal(z[i], 0xa5);
        struct rows r = {in, 301, 0, SIZE_MAX};
        assert_int_equal(png_deflate_rows(301, 100, 1, fill, &r, z, small), 0);
        for (size_t i = small; i < cap + 64; i++)
            assert_int_equal(z[i], 0xa5);
    }
    assert_int_equal(png_deflate(in, len, 301, 1, z, need), need); /* exactly enough */
    decodes_to(z, need, in, len);
    free(z);
    free(in);
}

/* A fill that fails stops the stream: 0, no row asked for after it. */
static void test_fill_fails(void **state)
{
    (void)state;
    size_t len;
    unsigned char *in = line_art(300, 400, 1, &len);
    size_t cap = png_deflate_rows_bound(301, 400);
    unsigned char *z = malloc(cap);
    struct rows r = {in, 301, 0, 250};
    assert_int_equal(png_deflate_rows(301, 400, 1, fill, &r, z, cap), 0);
    assert_int_equal(r.asked, 251);
    /* and the next image is whole again */
    r = (struct rows){in, 301, 0, SIZE_MAX};
    size_t zr = png_deflate_rows(301, 400, 1, fill, &r, z, cap);
    decodes_to(z, zr, in, len);
    free(z);
    free(in);
}

/* On line art the repeats to the left and above find nearly what a general
 * compressor finds: within a fifth of libdeflate's fastest level. */
static void test_as_small_as_a_general_compressor(void **state)
{
    (void)state;
    static const int sizes[][3] = {{1200, 900, 1}, {1000, 700, 3}};
    for (size_t k = 0; k < 2; k++) {
        size_t len;
        int w = sizes[k][0], h = sizes[k][1], bpp = sizes[k][2];
        unsigned char *in = line_art(w, h, bpp, &len);
        size_t ours = round_trip(in, 1 + (size_t)w * (size_t)bpp, (size_t)h, (size_t)bpp);
        struct libdeflate_compressor *c = libdeflate_alloc_compressor(1);
        size_t cap = libdeflate_zlib_compress_bound(c, len);
        unsigned char *z = malloc(cap);
        size_t theirs = libdeflate_zlib_compress(c, in, len, z, cap);
        libdeflate_free_compressor(c);
        free(z);
        assert_true(theirs > 0);
        assert_true((double)ours < 1.2 * (double)theirs);
        free(in);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small_and_empty),
        cmocka_unit_test(test_line_art),
        cmocka_unit_test(test_long_rows),
        cmocka_unit_test(test_noise),
        cmocka_unit_test(test_both_block_types),
        cmocka_unit_test(test_too_small),
        cmocka_unit_test(test_fill_fails),
        cmocka_unit_test(test_as_small_as_a_general_compressor),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
