/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* numfmt.c - see numfmt.h.
 *
 * The method is the classic one of the shortest round trip: a double v = m 2^e
 * reads back from any decimal inside its rounding interval, the points halfway
 * to its two neighbours (included when m is even, as round-half-even reading
 * then gives v).  Scaled by 10^k so that the interval is at least one unit wide,
 * the interval's end points become integers (exactly, in 128 bits); the
 * candidate with the most trailing zeros is the shortest text, and among several
 * the one nearest v is taken. */
#include "numfmt.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__extension__ typedef unsigned __int128 u128; /* GCC and clang: exact 128-bit products */

static const uint64_t pow10_64[20] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull,
                                      10000000000000000000ull};

/* 5^k for k <= 31 (5^31 < 2^73): x 10^k / 2^s is x 5^k / 2^(s - k), and a 55-bit x
 * times 5^31 still fits in 128 bits. */
static u128 pow5_128(int k)
{
    u128 p = 1;
    for (int i = 0; i < k; i++)
        p *= 5;
    return p;
}

static u128 pow5_table[32];

/* Filled when the program starts, before any thread: read only after. */
__attribute__((constructor)) static void pow5_fill(void)
{
    for (int i = 0; i < 32; i++)
        pow5_table[i] = pow5_128(i);
}

static u128 pow5(int k)
{
    return pow5_table[k];
}

static const char pairs[201] = "00010203040506070809101112131415161718192021222324"
                               "25262728293031323334353637383940414243444546474849"
                               "50515253545556575859606162636465666768697071727374"
                               "75767778798081828384858687888990919293949596979899";

/* The digits of x < 10^8, x > 0, most significant first; returns how many.  Two at
 * a time, from the table of the pairs 00-99, written from the end. */
static int digits_small(uint32_t x, char *out)
{
    char tmp[8];
    int n = 8;
    while (x >= 100) {
        uint32_t r = x % 100;
        x /= 100;
        memcpy(tmp + (n -= 2), pairs + 2 * r, 2);
    }
    if (x >= 10)
        memcpy(tmp + (n -= 2), pairs + 2 * x, 2);
    else
        tmp[--n] = (char)('0' + x);
    memcpy(out, tmp + n, (size_t)(8 - n));
    return 8 - n;
}

/* x < 10^8 as exactly eight digits: two halves of four, each two pairs, all 32-bit
 * and independent of each other. */
static void digits_8(uint32_t x, char *out)
{
    uint32_t h = x / 10000, l = x % 10000;
    memcpy(out, pairs + 2 * (h / 100), 2);
    memcpy(out + 2, pairs + 2 * (h % 100), 2);
    memcpy(out + 4, pairs + 2 * (l / 100), 2);
    memcpy(out + 6, pairs + 2 * (l % 100), 2);
}

/* The digits of q (q > 0), most significant first; returns how many: q cut into
 * pieces of eight digits, so that the long divisions are two at most. */
static int digits_of(uint64_t q, char *out)
{
    if (q < 100000000u)
        return digits_small((uint32_t)q, out);
    if (q < 10000000000000000u) {
        int n = digits_small((uint32_t)(q / 100000000u), out);
        digits_8((uint32_t)(q % 100000000u), out + n);
        return n + 8;
    }
    uint64_t r = q % 10000000000000000u;
    int n = digits_small((uint32_t)(q / 10000000000000000u), out);
    digits_8((uint32_t)(r / 100000000u), out + n);
    digits_8((uint32_t)(r % 100000000u), out + n + 8);
    return n + 16;
}

/* Lay out the significant digits d[0..n) of the value 0.d x 10^point like %g:
 * plain when the exponent is from -5 to 16, else d.ddde±XX. */
static size_t layout(bool neg, const char *d, int n, int point, char *buf)
{
    char *p = buf;
    if (neg)
        *p++ = '-';
    int x = point - 1; /* the exponent of scientific notation */
    if (x >= -5 && x < 17) {
        if (point <= 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -point; i++)
                *p++ = '0';
            memcpy(p, d, (size_t)n);
            p += n;
        } else if (point >= n) {
            memcpy(p, d, (size_t)n);
            p += n;
            for (int i = n; i < point; i++)
                *p++ = '0';
        } else {
            memcpy(p, d, (size_t)point);
            p += point;
            *p++ = '.';
            memcpy(p, d + point, (size_t)(n - point));
            p += n - point;
        }
    } else {
        *p++ = d[0];
        if (n > 1) {
            *p++ = '.';
            memcpy(p, d + 1, (size_t)(n - 1));
            p += n - 1;
        }
        p += sprintf(p, "e%c%02d", x < 0 ? '-' : '+', abs(x));
    }
    *p = '\0';
    return (size_t)(p - buf);
}

/* Every double, exactly, through printf: the fewest %.*e digits that read back.
 * Taken only outside the range of the fast path. */
static size_t slow_path(double v, char *buf)
{
    char t[40];
    int lo = 1, hi = 17;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        snprintf(t, sizeof t, "%.*e", mid - 1, v);
        if (strtod(t, NULL) == v)
            hi = mid;
        else
            lo = mid + 1;
    }
    snprintf(t, sizeof t, "%.*e", lo - 1, v);
    /* t is [-]d[.ddd]e±XX: take the digits and the exponent apart, then lay out */
    bool neg = t[0] == '-';
    const char *s = t + neg;
    char d[24];
    int n = 0;
    for (; *s && *s != 'e'; s++)
        if (*s != '.')
            d[n++] = *s;
    while (n > 1 && d[n - 1] == '0')
        n--;
    int x = atoi(s + 1);
    return layout(neg, d, n, x + 1, buf);
}

/* floor(x 10^k / 2^s) = floor(x 5^k / 2^(s - k)) and whether it is exact; s >= k. */
static uint64_t scaled(u128 x, int k, int s, bool *exact)
{
    u128 p = x * pow5(k);
    int sh = s - k;
    *exact = sh == 0 || (p & (((u128)1 << sh) - 1)) == 0;
    return (uint64_t)(p >> sh);
}

/* The decimal interval of the numbers that read back as v, scaled by 10^k to integers:
 * [cl, ch], and v itself as cv (rounded down; v_half_up when its fraction rounds up). */
struct interval {
    uint64_t cl, ch, cv;
    bool v_half_up;
    int k;
};

/* s <= 0: v is an integer times 2^-s; false when too large for the fast path. */
static bool interval_int(u128 xl, u128 xh, u128 xv, bool incl, int s, struct interval *iv)
{
    if (-s > 8)
        return false; /* above about 2^61 */
    *iv = (struct interval){(uint64_t)(xl << -s), (uint64_t)(xh << -s), (uint64_t)(xv << -s), false,
                            0};
    if (!incl) {
        iv->cl++;
        iv->ch--;
    }
    return true;
}

/* s > 0: the smallest k at which the interval holds an integer; false when too small for
 * the fast path. */
static bool interval_frac(u128 xl, u128 xh, u128 xv, bool incl, int s, struct interval *iv)
{
    /* the smallest k with (xh - xl) 10^k >= 2^s, i.e. (xh - xl) 5^k >= 2^(s - k):
     * the interval at least one unit wide */
    int k = (int)(((int64_t)(s - 2) * 78913) >> 18); /* about (s - 2) log10 2 */
    if (k < 0)
        k = 0;
    while (k < 31 && s - k < 127 && (xh - xl) * pow5(k) < ((u128)1 << (s - k)))
        k++;
    uint64_t cl, ch;
    for (;; k++) {
        if (k > 31 || s - k > 120)
            return false; /* below about 4e-16 */
        bool el, eh;
        cl = scaled(xl, k, s, &el);
        ch = scaled(xh, k, s, &eh);
        if (!el || !incl)
            cl++; /* ceil, or strictly above an excluded end */
        if (eh && !incl)
            ch--;
        if (cl <= ch)
            break;
    }
    u128 p = xv * pow5(k);
    int sh = s - k;
    uint64_t cv = (uint64_t)(p >> sh);
    u128 rem = sh ? p & (((u128)1 << sh) - 1) : 0, half = sh ? (u128)1 << (sh - 1) : 1;
    *iv = (struct interval){cl, ch, cv, sh && (rem > half || (rem == half && (cv & 1))), k};
    return true;
}

/* The candidate in [cl, ch] with the most trailing zeros, nearest v: q 10^j. */
static uint64_t shortest_in(const struct interval *iv, int *j_out)
{
    /* the most trailing zeros a candidate can have: the largest j at which the
     * interval still holds a multiple of 10^j, i.e. floor(ch / 10^j) is above
     * floor((cl - 1) / 10^j).  Divided by constants (multiplications), four
     * digits at a time first; c follows cv down. */
    uint64_t a = iv->ch, b = iv->cl ? iv->cl - 1 : 0, c = iv->cv;
    int j = 0;
    while (a / 10000 > b / 10000) {
        a /= 10000;
        b /= 10000;
        c /= 10000;
        j += 4;
    }
    while (a / 10 > b / 10) {
        a /= 10;
        b /= 10;
        c /= 10;
        j++;
    }
    uint64_t unit = pow10_64[j];
    /* the multiple of 10^j nearest v (v's scaled value cv + fraction) */
    uint64_t q0 = c, r = iv->cv - q0 * unit;
    bool up;
    if (j == 0)
        up = iv->v_half_up;
    else
        up = r > unit / 2 || (r == unit / 2 && (iv->v_half_up || (q0 & 1)));
    uint64_t q = up ? q0 + 1 : q0;
    if (q * unit > iv->ch)
        q--;
    else if (q * unit < iv->cl)
        q++;
    *j_out = j;
    return q;
}

size_t numfmt_double(double v, char buf[NUMFMT_SIZE])
{
    if (isnan(v))
        return (size_t)sprintf(buf, "nan");
    if (isinf(v))
        return (size_t)sprintf(buf, v < 0 ? "-inf" : "inf");
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    bool neg = bits >> 63;
    int be = (int)((bits >> 52) & 0x7ff);
    uint64_t frac = bits & ((1ull << 52) - 1);
    if (be == 0 && frac == 0)
        return layout(neg, "0", 1, 1, buf);
    if (be == 0)
        return slow_path(v, buf); /* subnormal */
    uint64_t m = frac | (1ull << 52);
    int e = be - 1075; /* v = m 2^e */
    /* In units of 2^(e-2): v = 4m, the upper end 4m + 2, the lower end 4m - 2, or
     * 4m - 1 when m is a power of two (the neighbour below is nearer). */
    u128 xv = (u128)4 * m, xh = xv + 2, xl = (frac == 0 && be > 1) ? xv - 1 : xv - 2;
    bool incl = (m & 1) == 0;
    int s = 2 - e; /* divide by 2^s */
    struct interval iv;
    if (!(s <= 0 ? interval_int(xl, xh, xv, incl, s, &iv)
                 : interval_frac(xl, xh, xv, incl, s, &iv)))
        return slow_path(v, buf);
    int j;
    uint64_t q = shortest_in(&iv, &j);
    char d[24];
    int n = digits_of(q, d);
    int tz = 0;
    while (n - tz > 1 && d[n - 1 - tz] == '0')
        tz++;
    /* value = q 10^(j - k) = 0.d 10^(n + j - k) */
    return layout(neg, d, n - tz, n + j - iv.k, buf);
}
