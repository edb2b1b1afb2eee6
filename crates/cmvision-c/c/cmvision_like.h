/*
 * A plain-C, CMVision-style low-level vision pipeline: threshold table lookup into a colour map,
 * run-length encoding, connected components by union-find over the runs, region extraction,
 * per-colour lists sorted by area, and density merging. Written as a baseline for the speed of
 * cmpack-vision and as a second implementation to check its output against; not part of the
 * robot's pipeline.
 *
 * The table has CMVision's 4/6/6 bits: a pixel's cell is (y>>4)<<12 | (u>>2)<<6 | (v>>2).
 */
#ifndef CMVISION_LIKE_H
#define CMVISION_LIKE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Cells of the threshold table. */
#define CMV_TABLE_CELLS 65536
/* The most colour classes (class indices are bytes). */
#define CMV_MAX_COLORS 256
/* Ends a chain of runs or a list of regions. */
#define CMV_NONE (-1)

/* Return values of cmv_segment. */
#define CMV_OK 0
#define CMV_ERROR_NO_MEMORY (-1)
#define CMV_ERROR_FRAME_SIZE (-2)

/* A horizontal stretch of one colour on one row. After cmv_segment, parent is the region's root
 * run (the region's first run in row order; a background run is its own root) and next is the
 * next run of the region's chain. */
typedef struct cmv_run {
    uint16_t x;
    uint16_t y;
    uint16_t width;
    uint8_t color;
    int32_t parent;
    int32_t next;
} cmv_run;

/* A connected region of one colour: inclusive box, area, sums of its pixels' column and row
 * indices, its chain of runs from run_start to run_end, and the next region of its colour list. */
typedef struct cmv_region {
    uint64_t sum_x;
    uint64_t sum_y;
    uint32_t area;
    uint16_t x1;
    uint16_t y1;
    uint16_t x2;
    uint16_t y2;
    uint8_t color;
    int32_t run_start;
    int32_t run_end;
    int32_t next;
} cmv_region;

typedef struct cmv_context cmv_context;

/* A context for the table (CMV_TABLE_CELLS cells, copied; cells naming a class at or past
 * class_count become background) and class_count classes' minimum areas and merge densities.
 * NULL when class_count is outside 1..CMV_MAX_COLORS or memory runs out. */
cmv_context *cmv_create(const uint8_t *table, int class_count, const uint32_t *min_area,
                        const double *merge_density);

/* Frees the context and its buffers. */
void cmv_destroy(cmv_context *ctx);

/* Segments a width x height planar image (each plane width * height bytes, rows top to bottom),
 * merging regions by density when merge is non-zero. Buffers grow only for a frame larger than
 * any before. Returns CMV_OK or a CMV_ERROR_ value (the results are then empty). */
int cmv_segment(cmv_context *ctx, const uint8_t *y, const uint8_t *u, const uint8_t *v, int width, int height,
                int merge);

/* The class of every pixel of the last frame, row-major. */
const uint8_t *cmv_color_map(const cmv_context *ctx);

/* The runs of the last frame, row by row, and how many there are. */
const cmv_run *cmv_runs(const cmv_context *ctx);
int cmv_run_count(const cmv_context *ctx);

/* All regions of the last frame, in order of their root runs (absorbed and too small ones
 * included); the colour lists index into it. */
const cmv_region *cmv_regions(const cmv_context *ctx);
int cmv_region_count(const cmv_context *ctx);

/* The first region of colour's list (largest first, linked by next), or CMV_NONE, and the
 * list's length. */
int32_t cmv_color_list(const cmv_context *ctx, int color);
int cmv_color_count(const cmv_context *ctx, int color);

/* sizeof(cmv_run) and sizeof(cmv_region), for checking a foreign declaration's layout. */
int cmv_run_size(void);
int cmv_region_size(void);

#ifdef __cplusplus
}
#endif

#endif
