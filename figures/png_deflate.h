/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* png_deflate.h - a zlib stream (RFC 1950/1951) for PNG scanlines of line art.
 *
 * A general compressor (libdeflate, zlib) looks for repeats anywhere in the last
 * 32 KiB and, even at its fastest level, hashes every byte a match covers: on the
 * figures, mostly runs of white, that is most of its time (libdeflate's level 1:
 * 170 ms for the 13 figures at 300 dpi).  Line art repeats in few places: the
 * pixel to the left, the one above, those above-left and above-right, and two
 * rows up.  Here each position is compared with those (sixteen bytes at a time)
 * and the longest repeat is taken, or else the byte is a literal: 24 ms for the
 * same figures, files 9 % larger.  Each block of 64 Ki tokens gets Huffman codes
 * of its own (a dynamic block), or the fixed codes when they are shorter, so noise
 * grows by an eighth at most.
 *
 * The stream decodes with any inflate: tests/test_png_deflate.c inflates it with
 * zlib and libdeflate and compares, and tests/fuzz_png_deflate.c does the same on
 * any input.
 */
#ifndef ROLLAB_PNG_DEFLATE_H
#define ROLLAB_PNG_DEFLATE_H

#include <stdbool.h>
#include <stddef.h>

/* The most png_deflate() writes for len bytes of input. */
size_t png_deflate_bound(size_t len);

/* Compress in[0..len) into out (cap bytes) as one zlib stream and return its
 * length, 0 when cap is too small.  row is the distance to the byte above (a PNG
 * scanline with its filter byte) and bpp to the byte to the left (bytes per
 * pixel); either may be 0 for none, and a distance beyond 32768 (deflate's
 * window) is not used.  One image at a time: the coder's buffers are the
 * process's, kept for the next image. */
size_t png_deflate(const unsigned char *in, size_t len, size_t row, size_t bpp, unsigned char *out,
                   size_t cap);

/* Scanline y, row bytes, written to dst; false to stop.  Called once per row, in
 * order. */
typedef bool (*png_row_fn)(void *ctx, size_t y, unsigned char *dst);

/* The most png_deflate_rows() writes for nrows scanlines of row bytes. */
size_t png_deflate_rows_bound(size_t row, size_t nrows);

/* The same stream for nrows scanlines of row bytes each, as fill writes them:
 * a strip of rows at a time (about 128 KiB) goes into one buffer that stays in
 * the cache, with the two rows before it.  0 when cap is too small, the buffer
 * cannot be had, or fill returned false. */
size_t png_deflate_rows(size_t row, size_t nrows, size_t bpp, png_row_fn fill, void *ctx,
                        unsigned char *out, size_t cap);

#endif
