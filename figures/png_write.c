/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#include "png_write.h"

#include <libdeflate.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "png_deflate.h"

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

/* One chunk: length, type, data, CRC of type and data. */
static bool chunk(FILE *fp, const char type[4], const unsigned char *data, size_t len)
{
    unsigned char head[8], tail[4];
    if (len > 0x7fffffffu)
        return false;
    put32(head, (uint32_t)len);
    memcpy(head + 4, type, 4);
    uint32_t crc = libdeflate_crc32(0, head + 4, 4);
    if (len)
        crc = libdeflate_crc32(crc, data, len);
    put32(tail, crc);
    return fwrite(head, 1, 8, fp) == 8 && (!len || fwrite(data, 1, len, fp) == len) &&
           fwrite(tail, 1, 4, fp) == 4;
}

static bool is_ascii(const char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s >= 0x80)
            return false;
    return true;
}

/* tEXt: key NUL text; iTXt: key NUL, compression flag 0, method 0, empty
 * language tag NUL, empty translated key NUL, UTF-8 text. */
static bool text_chunk(FILE *fp, const struct png_meta_text *t)
{
    size_t kl = strlen(t->key), tl = strlen(t->text);
    if (kl < 1 || kl > 79)
        return true; /* PNG keys are 1-79 bytes: such a key is not written */
    bool itxt = !is_ascii(t->text) || strcmp(t->key, PNG_META_KEY_REPRODUCE) == 0;
    size_t len = kl + 1 + (itxt ? 4 : 0) + tl;
    unsigned char *buf = malloc(len);
    if (!buf)
        return false;
    unsigned char *p = buf;
    memcpy(p, t->key, kl + 1);
    p += kl + 1;
    if (itxt) {
        memset(p, 0, 4);
        p += 4;
    }
    memcpy(p, t->text, tl);
    bool ok = chunk(fp, itxt ? "iTXt" : "tEXt", buf, len);
    free(buf);
    return ok;
}

/* The compressed image, kept for the next one of the process and grown as
 * needed: a fresh buffer per figure costs a page fault per 4 KiB. */
static unsigned char *z_buf;
static size_t z_cap;

/* At exit (or when the module is unloaded): what was kept for the next image. */
__attribute__((destructor)) static void png_write_release(void)
{
    free(z_buf);
    z_buf = NULL;
    z_cap = 0;
}

void *png_write_image_buffer(size_t need)
{
    const size_t huge = (size_t)2 << 20;
    if (need < huge)
        return malloc(need);
    size_t size = (need + huge - 1) / huge * huge;
    void *b = NULL;
    if (posix_memalign(&b, huge, size) != 0)
        return NULL;
    madvise(b, size, MADV_HUGEPAGE); /* a hint: without it, ordinary pages */
    return b;
}

/* One row in grey, the low byte of each pixel; false when a pixel of it is not grey
 * (R, G and B not all equal).  Without an early exit the loop vectorises. */
static bool grey_row(const uint32_t *restrict row, unsigned char *restrict o, int w)
{
    uint32_t bad = 0;
    for (int x = 0; x < w; x++) {
        uint32_t v = row[x];
        bad |= (v ^ (v >> 8)) & 0xffff; /* R != G or G != B */
        o[x] = (unsigned char)v;
    }
    return bad == 0;
}

/* One row in RGB: each 0x??RRGGBB pixel stored as the four bytes R G B 0, three
 * apart, so the next pixel overwrites the fourth.  The last pixel is stored byte
 * by byte, so nothing past the row is written. */
static void rgb_row(const uint32_t *restrict row, unsigned char *restrict o, int w)
{
    for (int x = 0; x < w - 1; x++) {
        uint32_t v = row[x];
        unsigned char b[4] = {(unsigned char)(v >> 16), (unsigned char)(v >> 8), (unsigned char)v,
                              0};
        memcpy(o + 3 * (size_t)x, b, 4);
    }
    uint32_t v = row[w - 1];
    unsigned char *p = o + 3 * (size_t)(w - 1);
    p[0] = (unsigned char)(v >> 16);
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)v;
}

/* The image as png_deflate_rows() asks for it: per row a filter byte (0, none)
 * then the samples. */
struct rows {
    const unsigned char *px;
    size_t stride;
    int w;
    bool grey;     /* one byte a pixel, while every row is grey */
    bool not_grey; /* a row that was not: start again in RGB */
};

static bool fill_row(void *ctx, size_t y, unsigned char *dst)
{
    struct rows *r = ctx;
    const uint32_t *row = (const uint32_t *)(const void *)(r->px + y * r->stride);
    dst[0] = 0;
    if (!r->grey) {
        rgb_row(row, dst + 1, r->w);
        return true;
    }
    r->not_grey = !grey_row(row, dst + 1, r->w);
    return !r->not_grey;
}

/* The image compressed into z_buf, in grey when every pixel is grey, else in RGB:
 * its length, 0 when out of memory. */
static size_t compress(const unsigned char *px, int w, int h, size_t stride, bool *grey)
{
    struct rows r = {px, stride, w, true, false};
    for (;;) {
        size_t bpp = r.grey ? 1 : 3, row = 1 + bpp * (size_t)w;
        size_t cap = png_deflate_rows_bound(row, (size_t)h);
        if (cap > z_cap) {
            unsigned char *b = png_write_image_buffer(cap);
            if (!b)
                return 0;
            free(z_buf);
            z_buf = b;
            z_cap = cap;
        }
        size_t zlen = png_deflate_rows(row, (size_t)h, bpp, fill_row, &r, z_buf, cap);
        if (zlen || !r.not_grey) {
            *grey = r.grey;
            return zlen;
        }
        r.grey = r.not_grey = false; /* a colour row: again, in RGB */
    }
}

enum rb_status png_write_rgb24(FILE *fp, const unsigned char *pixels, int width, int height,
                               size_t stride, double dpi, const struct png_meta_text *texts,
                               size_t ntexts)
{
    if (!fp || !pixels || width <= 0 || height <= 0 || stride < (size_t)width * 4 ||
        !(dpi > 0 && dpi < 1e6))
        return RB_EINVAL;
    bool grey;
    size_t zlen = compress(pixels, width, height, stride, &grey);
    if (!zlen)
        return RB_ENOMEM;
    unsigned char *zbuf = z_buf;

    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char ihdr[13], phys[9];
    put32(ihdr, (uint32_t)width);
    put32(ihdr + 4, (uint32_t)height);
    ihdr[8] = 8;                        /* bit depth */
    ihdr[9] = grey ? 0 : 2;             /* colour type: grey or RGB */
    ihdr[10] = ihdr[11] = ihdr[12] = 0; /* deflate, adaptive filtering, no interlace */
    uint32_t ppm = (uint32_t)lround(dpi / 0.0254);
    put32(phys, ppm);
    put32(phys + 4, ppm);
    phys[8] = 1; /* unit: metre */

    bool ok = fwrite(signature, 1, 8, fp) == 8 && chunk(fp, "IHDR", ihdr, 13) &&
              chunk(fp, "pHYs", phys, 9);
    for (size_t i = 0; ok && i < ntexts && i < PNG_META_MAX_TEXTS; i++)
        ok = text_chunk(fp, &texts[i]);
    ok = ok && chunk(fp, "IDAT", zbuf, zlen) && chunk(fp, "IEND", NULL, 0);
    return ok ? RB_OK : RB_EIO;
}
