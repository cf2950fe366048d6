/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* fuzz_png_deflate.c - libFuzzer target for the PNG compressor
 * (figures/png_deflate.h): the input's first byte gives the row length (0-255),
 * the second the bytes per pixel (0-4), the rest is compressed both ways (one
 * buffer; whole rows through the callback), and each stream must be within its
 * bound and inflate (libdeflate's decompressor) to exactly the input. */
#include <libdeflate.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "png_deflate.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

struct rows {
    const uint8_t *in;
    size_t row;
};

static bool fill(void *ctx, size_t y, unsigned char *dst)
{
    const struct rows *r = ctx;
    memcpy(dst, r->in + y * r->row, r->row);
    return true;
}

static void check(const unsigned char *z, size_t zlen, size_t cap, const uint8_t *in, size_t len)
{
    static struct libdeflate_decompressor *d;
    if (!d && !(d = libdeflate_alloc_decompressor()))
        abort();
    if (zlen == 0 || zlen > cap)
        abort();
    unsigned char *back = malloc(len + 1);
    size_t out = 0;
    if (!back ||
        libdeflate_zlib_decompress(d, z, zlen, back, len + 1, &out) != LIBDEFLATE_SUCCESS ||
        out != len || memcmp(back, in, len) != 0)
        abort();
    free(back);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2)
        return 0;
    size_t row = data[0], bpp = data[1] % 5;
    const uint8_t *in = data + 2;
    size_t len = size - 2;

    size_t cap = png_deflate_bound(len);
    unsigned char *z = malloc(cap);
    if (!z)
        return 0;
    check(z, png_deflate(in, len, row, bpp, z, cap), cap, in, len);
    free(z);

    if (row == 0)
        return 0;
    size_t nrows = len / row;
    cap = png_deflate_rows_bound(row, nrows);
    z = malloc(cap);
    if (!z)
        return 0;
    struct rows r = {in, row};
    check(z, png_deflate_rows(row, nrows, bpp, fill, &r, z, cap), cap, in, nrows * row);
    free(z);
    return 0;
}
