/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_png_rows.c - the PNG writer's row conversion (figures/png_write.c): images
 * of many sizes one after another (the kept buffers grow), grey ones that turn out
 * to be RGB at their very last pixel, in the first strip of rows or many strips on,
 * and widths that leave every remainder of a vector loop, all decoded by libpng
 * (png_meta_read) to exactly the pixels written. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "harness.h"
#include "png_meta.h"
#include "png_write.h"

static char *dir;

static int setup(void **state)
{
    (void)state;
    dir = make_temp_dir();
    return dir ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    rm_rf(dir);
    free(dir);
    return 0;
}

/* Line art: white, with grey (or coloured) strokes; a junk high byte as cairo's RGB24
 * may leave.  Rows are `stride` bytes apart, exactly (no slack after the last). */
static uint32_t *line_art(int w, int h, size_t stride, bool colour, unsigned seed)
{
    uint32_t *px = malloc((size_t)h * stride);
    assert_non_null(px);
    unsigned s = seed;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            s = s * 1103515245u + 12345u;
            uint32_t g = (x + 3 * y) % 17 < 2 ? (s >> 8) & 0xff : 255;
            uint32_t v = g << 16 | g << 8 | g;
            if (colour && g != 255 && (s >> 20) % 2)
                v = ((s >> 8) & 0xff) << 16 | ((s >> 16) & 0xff) << 8 | g;
            px[(size_t)y * (stride / 4) + (size_t)x] = (0x5au << 24) | v;
        }
    return px;
}

/* Written, read back by libpng: the colour type and every pixel as written. */
static void expect_roundtrip(const uint32_t *px, int w, int h, size_t stride, int want_type)
{
    char path[600];
    snprintf(path, sizeof path, "%s/rows.png", dir);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    struct png_meta_text tx[1] = {{"Title", "rows"}};
    assert_int_equal(png_write_rgb24(f, (const unsigned char *)px, w, h, stride, 300, tx, 1),
                     RB_OK);
    assert_int_equal(fclose(f), 0);
    size_t len;
    unsigned char *bytes = (unsigned char *)read_file(path, &len);
    assert_non_null(bytes);
    assert_true(len > 25);
    assert_int_equal(bytes[25], want_type); /* IHDR colour type: 0 grey, 2 RGB */
    free(bytes);
    struct png_meta_image img;
    assert_int_equal(png_meta_read(path, &img), RB_OK);
    assert_int_equal(img.width, w);
    assert_int_equal(img.height, h);
    assert_true(img.has_phys);
    assert_string_equal(png_meta_text(&img, "Title"), "rows");
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t v = px[(size_t)y * (stride / 4) + (size_t)x];
            const unsigned char *o = img.rgb + 3 * ((size_t)y * (size_t)w + (size_t)x);
            if (o[0] != ((v >> 16) & 0xff) || o[1] != ((v >> 8) & 0xff) || o[2] != (v & 0xff))
                fail_msg("%dx%d pixel (%d, %d): read %02x%02x%02x, written %06x", w, h, x, y, o[0],
                         o[1], o[2], v & 0xffffff);
        }
    png_meta_free(&img);
}

static void test_widths(void **state)
{
    (void)state;
    for (int w = 1; w <= 40; w++) {
        uint32_t *g = line_art(w, 3, 4 * (size_t)w, false, (unsigned)w);
        expect_roundtrip(g, w, 3, 4 * (size_t)w, 0);
        free(g);
        uint32_t *c = line_art(w, 3, 4 * (size_t)w + 8, true, (unsigned)w);
        c[0] = 0x00102030; /* not grey from the first pixel */
        expect_roundtrip(c, w, 3, 4 * (size_t)w + 8, 2);
        free(c);
    }
}

/* Grey to the last pixel, which is not: stored RGB, every row converted again. */
static void test_colour_at_the_end(void **state)
{
    (void)state;
    int w = 301, h = 77;
    uint32_t *px = line_art(w, h, 4 * (size_t)w, false, 9);
    px[(size_t)w * (size_t)h - 1] = 0xff0000;
    expect_roundtrip(px, w, h, 4 * (size_t)w, 2);
    /* one channel off by one in a middle row */
    px[(size_t)w * (size_t)h - 1] = 0xffffff;
    px[(size_t)w * 40 + 150] = 0x808081;
    expect_roundtrip(px, w, h, 4 * (size_t)w, 2);
    px[(size_t)w * 40 + 150] = 0x808080;
    expect_roundtrip(px, w, h, 4 * (size_t)w, 0);
    free(px);
    /* many strips of grey rows compressed before the colour is met */
    w = 1000;
    h = 700;
    px = line_art(w, h, 4 * (size_t)w, false, 11);
    px[(size_t)w * (size_t)h - 1] = 0x00ff00;
    expect_roundtrip(px, w, h, 4 * (size_t)w, 2);
    free(px);
}

/* Sizes one after another in the process, grey and RGB: the buffers kept for the
 * next image grow, and a smaller image after a larger one is whole. */
static void test_sizes_one_after_another(void **state)
{
    (void)state;
    const int sizes[][2] = {{999, 1000}, {1000, 1000}, {1250, 1000}, {640, 480}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int w = sizes[i][0], h = sizes[i][1];
        for (int colour = 0; colour < 2; colour++) {
            uint32_t *px = line_art(w, h, 4 * (size_t)w, colour, (unsigned)(i + 1));
            if (colour)
                px[0] = 0x0000ff;
            expect_roundtrip(px, w, h, 4 * (size_t)w, colour ? 2 : 0);
            free(px);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_widths),
        cmocka_unit_test(test_colour_at_the_end),
        cmocka_unit_test(test_sizes_one_after_another),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
