/*
 * The CMVision algorithm, stage by stage, over flat arrays of runs and regions that the context
 * owns. See cmvision_like.h.
 */
#include "cmvision_like.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* Bits of a radix digit when sorting region lists. */
#define CMV_RADIX_BITS 8
#define CMV_RADIX (1 << CMV_RADIX_BITS)
#define CMV_RADIX_MASK (CMV_RADIX - 1)

struct cmv_context {
    uint8_t table[CMV_TABLE_CELLS];
    int class_count;
    uint32_t min_area[CMV_MAX_COLORS];
    double merge_density[CMV_MAX_COLORS];

    /* One byte more than the frame: the run encoder's row terminator. */
    uint8_t *cmap;
    size_t cmap_capacity;
    cmv_run *runs;
    /* The region of each root run, during extraction. */
    int32_t *region_of_run;
    size_t run_capacity;
    cmv_region *regions;
    size_t region_capacity;

    int run_count;
    int region_count;
    int32_t list[CMV_MAX_COLORS];
    int list_count[CMV_MAX_COLORS];
};

cmv_context *cmv_create(const uint8_t *table, int class_count, const uint32_t *min_area,
                        const double *merge_density)
{
    cmv_context *ctx;
    int i;

    if (class_count < 1 || class_count > CMV_MAX_COLORS) return NULL;
    ctx = calloc(1, sizeof(*ctx));
    if (!ctx) return NULL;
    for (i = 0; i < CMV_TABLE_CELLS; i++) {
        ctx->table[i] = (table[i] < class_count) ? table[i] : 0;
    }
    ctx->class_count = class_count;
    for (i = 0; i < class_count; i++) {
        ctx->min_area[i] = min_area[i];
        ctx->merge_density[i] = merge_density[i];
    }
    for (i = 0; i < CMV_MAX_COLORS; i++) ctx->list[i] = CMV_NONE;
    return ctx;
}

void cmv_destroy(cmv_context *ctx)
{
    if (!ctx) return;
    free(ctx->cmap);
    free(ctx->runs);
    free(ctx->region_of_run);
    free(ctx->regions);
    free(ctx);
}

/* Grows *buffer to hold count elements of size bytes each; 0 when memory runs out. */
static int grow(void **buffer, size_t *capacity, size_t count, size_t size)
{
    void *grown;
    if (count <= *capacity) return 1;
    grown = realloc(*buffer, count * size);
    if (!grown) return 0;
    *buffer = grown;
    *capacity = count;
    return 1;
}

/* Each pixel's class from the threshold table. */
static void threshold_image(const uint8_t *table, const uint8_t *y, const uint8_t *u, const uint8_t *v,
                            uint8_t *cmap, int pixels)
{
    int i;
    for (i = 0; i < pixels; i++) {
        cmap[i] = table[((y[i] >> 4) << 12) | ((u[i] >> 2) << 6) | (v[i] >> 2)];
    }
}

/* Run-length encodes the colour map row by row. Background runs are not stored, except the run
 * that ends a row, so every row has at least one run and its last run ends at the row's end.
 * Each run starts as its own parent. The map needs one byte past its end: each row is ended by
 * a terminator unlike its last pixel, which the byte after the row is replaced by meanwhile. */
static int encode_runs(cmv_run *out, uint8_t *cmap, int width, int height)
{
    int x, y, start, count = 0;
    uint8_t color, saved;
    uint8_t *row;
    cmv_run run;

    for (y = 0; y < height; y++) {
        row = cmap + (size_t)y * (size_t)width;
        saved = row[width];
        row[width] = (uint8_t)(row[width - 1] ^ 1);
        run.y = (uint16_t)y;
        run.next = CMV_NONE;
        x = 0;
        while (x < width) {
            color = row[x];
            start = x;
            while (row[x] == color) x++;
            if (color != 0 || x >= width) {
                run.x = (uint16_t)start;
                run.width = (uint16_t)(x - start);
                run.color = color;
                run.parent = count;
                out[count++] = run;
            }
        }
        row[width] = saved;
    }
    return count;
}

/* The root of run i's tree, pointing every run on the way straight at it. */
static int32_t find_root(cmv_run *map, int32_t i)
{
    int32_t root = i, next;
    while (map[root].parent != root) root = map[root].parent;
    while (map[i].parent != root) {
        next = map[i].parent;
        map[i].parent = root;
        i = next;
    }
    return root;
}

/* Joins overlapping same-colour runs of adjacent rows into trees in the parent fields, walking
 * each row (l1) and the row above (l2) in step; the smaller root index becomes the parent, so a
 * region's root is its first run. Then every run's parent is pointed at its root. */
static void connect_components(cmv_run *map, int num)
{
    int l1, l2, i, end1, end2;
    int32_t root1, root2;

    if (num == 0) return;
    l2 = 0;
    l1 = 1;
    while (l1 < num && map[l1].y == 0) l1++;
    while (l1 < num) {
        const cmv_run *r1 = &map[l1], *r2 = &map[l2];
        end1 = r1->x + r1->width;
        end2 = r2->x + r2->width;
        if (r1->color == r2->color && r1->color != 0 && r2->x < end1 && r1->x < end2) {
            root1 = find_root(map, l1);
            root2 = find_root(map, l2);
            if (root1 < root2) {
                map[root2].parent = root1;
            } else if (root2 < root1) {
                map[root1].parent = root2;
            }
        }
        /* Step past whichever run ends first (both at a row's end). */
        if (end2 >= end1) l1++;
        if (end2 <= end1) l2++;
    }
    /* Parents come before their runs, so each parent's parent is already its root. */
    for (i = 0; i < num; i++) map[i].parent = map[map[i].parent].parent;
}

/* One region per root run of a class colour, in order of the roots, with its runs chained from
 * the root down. Returns the number of regions. */
static int extract_regions(cmv_region *reg, cmv_run *map, int32_t *region_of_run, int num)
{
    int i, n = 0;
    int32_t b;
    uint64_t w;
    cmv_region *r;

    for (i = 0; i < num; i++) {
        const cmv_run *run = &map[i];
        if (run->color == 0) continue;
        w = run->width;
        if (run->parent == i) {
            region_of_run[i] = n;
            r = &reg[n++];
            r->color = run->color;
            r->area = run->width;
            r->x1 = run->x;
            r->y1 = run->y;
            r->x2 = (uint16_t)(run->x + run->width - 1);
            r->y2 = run->y;
            r->sum_x = w * run->x + w * (w - 1) / 2;
            r->sum_y = w * run->y;
            r->run_start = r->run_end = i;
            r->next = CMV_NONE;
        } else {
            b = region_of_run[run->parent];
            r = &reg[b];
            r->area += run->width;
            if (run->x < r->x1) r->x1 = run->x;
            if (run->x + run->width - 1 > r->x2) r->x2 = (uint16_t)(run->x + run->width - 1);
            r->y2 = run->y;
            r->sum_x += w * run->x + w * (w - 1) / 2;
            r->sum_y += w * run->y;
            map[r->run_end].next = i;
            r->run_end = i;
        }
    }
    return n;
}

/* A region's key for sorting: its area, or its index (id). */
static uint32_t sort_key(const cmv_region *reg, int32_t i, int by_area)
{
    return by_area ? reg[i].area : (uint32_t)i;
}

/* Sorts a linked list of regions by a stable radix sort, least significant digit first: by
 * decreasing area, or by increasing index. Returns the new head. */
static int32_t sort_region_list(cmv_region *reg, int32_t list, int by_area)
{
    int32_t head[CMV_RADIX], tail[CMV_RADIX];
    int32_t p, next, last;
    uint32_t largest = 0, key;
    int shift, slot, j;

    for (p = list; p != CMV_NONE; p = reg[p].next) {
        key = sort_key(reg, p, by_area);
        if (key > largest) largest = key;
    }
    for (shift = 0; shift < 32 && (largest >> shift) != 0; shift += CMV_RADIX_BITS) {
        for (j = 0; j < CMV_RADIX; j++) head[j] = tail[j] = CMV_NONE;
        /* Deal the list into buckets, keeping the order within each. */
        for (p = list; p != CMV_NONE; p = next) {
            next = reg[p].next;
            slot = (int)((sort_key(reg, p, by_area) >> shift) & CMV_RADIX_MASK);
            reg[p].next = CMV_NONE;
            if (tail[slot] == CMV_NONE) {
                head[slot] = p;
            } else {
                reg[tail[slot]].next = p;
            }
            tail[slot] = p;
        }
        /* Join the buckets: highest digit first for areas, lowest first for indices. */
        list = last = CMV_NONE;
        for (j = 0; j < CMV_RADIX; j++) {
            slot = by_area ? CMV_RADIX - 1 - j : j;
            if (head[slot] == CMV_NONE) continue;
            if (last == CMV_NONE) {
                list = head[slot];
            } else {
                reg[last].next = head[slot];
            }
            last = tail[slot];
        }
    }
    return list;
}

/* Lists the regions of each class colour of at least its minimum area, in index order, then
 * sorts each list by decreasing area (ties stay in index order). */
static void separate_regions(cmv_context *ctx)
{
    int32_t tail[CMV_MAX_COLORS];
    cmv_region *reg = ctx->regions;
    int i, c;

    for (c = 0; c < CMV_MAX_COLORS; c++) {
        ctx->list[c] = tail[c] = CMV_NONE;
        ctx->list_count[c] = 0;
    }
    for (i = 0; i < ctx->region_count; i++) {
        c = reg[i].color;
        if (reg[i].area < ctx->min_area[c]) continue;
        reg[i].next = CMV_NONE;
        if (tail[c] == CMV_NONE) {
            ctx->list[c] = i;
        } else {
            reg[tail[c]].next = i;
        }
        tail[c] = i;
        ctx->list_count[c]++;
    }
    for (c = 1; c < ctx->class_count; c++) ctx->list[c] = sort_region_list(reg, ctx->list[c], 1);
}

/* Whether a and b together fill more than density of the box bounding both. */
static int passes_density_test(const cmv_region *a, const cmv_region *b, double density)
{
    int x1 = a->x1 < b->x1 ? a->x1 : b->x1;
    int y1 = a->y1 < b->y1 ? a->y1 : b->y1;
    int x2 = a->x2 > b->x2 ? a->x2 : b->x2;
    int y2 = a->y2 > b->y2 ? a->y2 : b->y2;
    uint64_t box_area = (uint64_t)(x2 - x1 + 1) * (uint64_t)(y2 - y1 + 1);
    return (double)(a->area + b->area) > density * (double)box_area;
}

/* Adds region b's pixels and chain of runs to region a. */
static void absorb_region(cmv_region *a, const cmv_region *b, cmv_run *map)
{
    if (b->x1 < a->x1) a->x1 = b->x1;
    if (b->y1 < a->y1) a->y1 = b->y1;
    if (b->x2 > a->x2) a->x2 = b->x2;
    if (b->y2 > a->y2) a->y2 = b->y2;
    a->area += b->area;
    a->sum_x += b->sum_x;
    a->sum_y += b->sum_y;
    map[a->run_end].next = b->run_start;
    a->run_end = b->run_end;
}

/* Merges one colour's list (largest first) in passes until a pass merges nothing. In a pass,
 * each region in turn is offered every region after it, in list order, again and again while
 * it keeps growing; absorbed regions leave the list, which is sorted again after the pass.
 * Returns the number of regions absorbed. */
static int merge_regions(cmv_region *reg, cmv_run *map, int32_t *list, double density)
{
    int32_t p, q, s;
    int merged, grew, total = 0;

    do {
        merged = 0;
        for (p = *list; p != CMV_NONE; p = reg[p].next) {
            do {
                grew = 0;
                s = p;
                for (q = reg[p].next; q != CMV_NONE; q = reg[q].next) {
                    if (passes_density_test(&reg[p], &reg[q], density)) {
                        absorb_region(&reg[p], &reg[q], map);
                        reg[s].next = reg[q].next;
                        merged++;
                        grew = 1;
                    } else {
                        s = q;
                    }
                }
            } while (grew);
        }
        if (merged) {
            /* Regions that grew may now tie with others: order by index, then by area. */
            *list = sort_region_list(reg, *list, 0);
            *list = sort_region_list(reg, *list, 1);
        }
        total += merged;
    } while (merged);
    return total;
}

int cmv_segment(cmv_context *ctx, const uint8_t *y, const uint8_t *u, const uint8_t *v, int width, int height,
                int merge)
{
    size_t pixels;
    int c;

    ctx->run_count = ctx->region_count = 0;
    for (c = 0; c < CMV_MAX_COLORS; c++) {
        ctx->list[c] = CMV_NONE;
        ctx->list_count[c] = 0;
    }
    if (width < 1 || height < 1 || width > 65535 || height > 65535) return CMV_ERROR_FRAME_SIZE;
    pixels = (size_t)width * (size_t)height;
    /* Run and region indices are 32-bit. */
    if (pixels > 0x7fffffff) return CMV_ERROR_FRAME_SIZE;
    if (!grow((void **)&ctx->cmap, &ctx->cmap_capacity, pixels + 1, 1)) return CMV_ERROR_NO_MEMORY;
    if (pixels > ctx->run_capacity) {
        size_t capacity = ctx->run_capacity;
        if (!grow((void **)&ctx->runs, &capacity, pixels, sizeof(cmv_run))) return CMV_ERROR_NO_MEMORY;
        if (!grow((void **)&ctx->region_of_run, &ctx->run_capacity, pixels, sizeof(int32_t))) {
            return CMV_ERROR_NO_MEMORY;
        }
    }

    threshold_image(ctx->table, y, u, v, ctx->cmap, (int)pixels);
    ctx->run_count = encode_runs(ctx->runs, ctx->cmap, width, height);
    connect_components(ctx->runs, ctx->run_count);
    /* A region has at least one run. */
    if (!grow((void **)&ctx->regions, &ctx->region_capacity, (size_t)ctx->run_count, sizeof(cmv_region))) {
        ctx->run_count = 0;
        return CMV_ERROR_NO_MEMORY;
    }
    ctx->region_count = extract_regions(ctx->regions, ctx->runs, ctx->region_of_run, ctx->run_count);
    separate_regions(ctx);
    if (merge) {
        for (c = 1; c < ctx->class_count; c++) {
            ctx->list_count[c] -= merge_regions(ctx->regions, ctx->runs, &ctx->list[c], ctx->merge_density[c]);
        }
    }
    return CMV_OK;
}

const uint8_t *cmv_color_map(const cmv_context *ctx)
{
    return ctx->cmap;
}

const cmv_run *cmv_runs(const cmv_context *ctx)
{
    return ctx->runs;
}

int cmv_run_count(const cmv_context *ctx)
{
    return ctx->run_count;
}

const cmv_region *cmv_regions(const cmv_context *ctx)
{
    return ctx->regions;
}

int cmv_region_count(const cmv_context *ctx)
{
    return ctx->region_count;
}

int32_t cmv_color_list(const cmv_context *ctx, int color)
{
    return (color >= 0 && color < CMV_MAX_COLORS) ? ctx->list[color] : CMV_NONE;
}

int cmv_color_count(const cmv_context *ctx, int color)
{
    return (color >= 0 && color < CMV_MAX_COLORS) ? ctx->list_count[color] : 0;
}

int cmv_run_size(void)
{
    return (int)sizeof(cmv_run);
}

int cmv_region_size(void)
{
    return (int)sizeof(cmv_region);
}
