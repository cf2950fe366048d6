/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* png_write.h - PNG files straight from a cairo image.
 *
 * The figures' PNGs are line art on white: most rows are runs of one colour and
 * many images are grey only.  The rows go from the cairo surface
 * (CAIRO_FORMAT_RGB24: one uint32 0x00RRGGBB per pixel), a strip at a time, into
 * unfiltered scanlines (filter type 0, which compresses line art as well as the
 * adaptive filters do) that figures/png_deflate.h compresses while they are in
 * the cache; libdeflate gives the checksums.
 *
 * The file: 8-bit grey when every pixel is grey, else 8-bit RGB; pHYs with the
 * resolution in pixels per metre (dpi / 0.0254); text chunks, tEXt for ASCII
 * values and iTXt (UTF-8, uncompressed) otherwise and always for the key
 * PNG_META_KEY_REPRODUCE (png_meta.h); no time chunk, so equal
 * pixels give equal bytes.  png_meta_read() (png_meta.h) reads it back.
 */
#ifndef ROLLAB_PNG_WRITE_H
#define ROLLAB_PNG_WRITE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "png_meta.h"
#include "status.h"

/* Encode width x height pixels of a cairo RGB24 image, rows `stride` bytes apart,
 * and write the PNG file to fp.  RB_EINVAL for an empty image or a bad dpi,
 * RB_ENOMEM, RB_EIO when a write to fp fails (errno says why). */
enum rb_status png_write_rgb24(FILE *fp, const unsigned char *pixels, int width, int height,
                               size_t stride, double dpi, const struct png_meta_text *texts,
                               size_t ntexts);

/* A buffer of at least `need` bytes for a whole image (free() it; NULL when out of
 * memory).  From 2 MiB up it is aligned to huge pages and asks the kernel for them:
 * a figure's buffers are touched once per figure, and a page fault per 2 MiB
 * instead of one per 4 KiB is a tenth less time for the figure set at 300 dpi. */
void *png_write_image_buffer(size_t need);

#endif
