// The disk pixels of an R x R Nusselt-projected view. Pixel (i, j) has centre
// q = ((2i+1-R)/R, (2j+1-R)/R) and looks along d = (q.x, q.y, sqrt(1 - |q|^2)); it belongs to the
// view iff |q| < 1 (an exact integer test). Each disk pixel carries the same cosine-weighted
// solid angle pi/N_disk, so E = pi * sum(L) / N_disk. Only disk pixels are stored, row by row.
// Requires NU_VIEW_RES; declares the row table in shared memory.

#if NU_VIEW_RES == 8
#define NU_DISK_PIXELS NU_DISK_PIXELS_8
#elif NU_VIEW_RES == 16
#define NU_DISK_PIXELS NU_DISK_PIXELS_16
#elif NU_VIEW_RES == 32
#define NU_DISK_PIXELS NU_DISK_PIXELS_32
#elif NU_VIEW_RES == 64
#define NU_DISK_PIXELS NU_DISK_PIXELS_64
#else
#error NU_VIEW_RES must be 8, 16, 32 or 64
#endif

// Per row: x, the first column inside the disk; y, the index of that pixel in the disk-pixel
// arrays. One word pair, read at once (a shared-memory read is a loop over the SIMD lanes on
// llvmpipe, whatever its width).
shared uvec2 disk_rows[NU_VIEW_RES];

// Twice the pixel centre's offset from the view centre, in pixels: 2i+1-R (exact integers).
int disk_twice_offset(uint i) { return 2 * int(i) + 1 - NU_VIEW_RES; }

bool disk_contains(uint i, uint j) {
  int x = disk_twice_offset(i), y = disk_twice_offset(j);
  return x * x + y * y < NU_VIEW_RES * NU_VIEW_RES;
}

// Columns [first, R-1-first] of a row are inside the disk (the disk is symmetric).
uint disk_row_width(uint first) { return uint(NU_VIEW_RES) - 2u * first; }

// Fills the row table; every invocation of the workgroup must call it (it has barriers).
void disk_build_rows(uint thread, uint threads) {
  for (uint j = thread; j < uint(NU_VIEW_RES); j += threads) {
    uint first = 0u;
    while (first < uint(NU_VIEW_RES) / 2u && !disk_contains(first, j)) ++first;
    disk_rows[j].x = first;
  }
  barrier();
  if (thread == 0u) {
    uint start = 0u;
    for (uint j = 0u; j < uint(NU_VIEW_RES); ++j) {
      disk_rows[j].y = start;
      start += disk_row_width(disk_rows[j].x);
    }
  }
  barrier();
}

// Direction of pixel (i, j) in view space.
vec3 disk_direction(uint i, uint j) {
  float x = float(disk_twice_offset(i)) / float(NU_VIEW_RES);
  float y = float(disk_twice_offset(j)) / float(NU_VIEW_RES);
  return vec3(x, y, sqrt(max(0.0, 1.0 - x * x - y * y)));
}

// Index of disk pixel (i, j) in the disk-pixel arrays (the pixel must be inside the disk).
uint disk_index(uint i, uint j) {
  uvec2 row = disk_rows[j];
  return row.y + (i - row.x);
}
