#ifndef RILL_BLOCK_SCAN_INCLUDED
#define RILL_BLOCK_SCAN_INCLUDED

// Sums and exclusive prefix sums over the threads of one group, one value per thread. The scan is the
// work-efficient one of Blelloch 1990 ("Prefix sums and their applications", CMU-CS-90-190): an
// up-sweep that builds partial sums in a balanced tree and a down-sweep that turns them into
// prefixes, O(n) additions in 2 log2(n) steps, as laid out for GPUs by Harris, Sengupta & Owens
// (GPU Gems 3, ch. 39, 2007). Callers give each thread a run of SCAN_ITEMS_PER_THREAD consecutive
// entries and scan it serially, Blelloch's answer to more items than processors, so the tree has
// one leaf per thread.

#define SCAN_THREADS 256
#define SCAN_ITEMS_PER_THREAD 32
#define SCAN_ITEMS (SCAN_THREADS * SCAN_ITEMS_PER_THREAD)   // mirrored by CountingSpatialSort.ItemsPerScanBlock

groupshared uint scanTree[SCAN_THREADS];

// The sum of value over the group's threads, returned to every thread. A tree, not atomics: the
// same additions in the same order on every device.
uint GroupSum(uint thread, uint value)
{
    scanTree[thread] = value;
    GroupMemoryBarrierWithGroupSync();
    for (uint stride = SCAN_THREADS / 2; stride > 0; stride >>= 1)
    {
        if (thread < stride)
            scanTree[thread] += scanTree[thread + stride];
        GroupMemoryBarrierWithGroupSync();
    }
    uint sum = scanTree[0];
    GroupMemoryBarrierWithGroupSync();
    return sum;
}

// The sum of value over the threads before this one.
uint GroupExclusiveScan(uint thread, uint value)
{
    scanTree[thread] = value;

    // Up-sweep: after the pass with distance d, scanTree[i] holds the sum of the 2d leaves ending at i
    // for every i = 2d m - 1.
    uint d;
    for (d = 1; d < SCAN_THREADS; d <<= 1)
    {
        GroupMemoryBarrierWithGroupSync();
        uint right = (2 * thread + 2) * d - 1;
        if (right < SCAN_THREADS)
            scanTree[right] += scanTree[right - d];
    }
    GroupMemoryBarrierWithGroupSync();
    if (thread == 0)
        scanTree[SCAN_THREADS - 1] = 0;

    // Down-sweep: each node passes its prefix to its left child and prefix + left sum to its right one.
    for (d = SCAN_THREADS / 2; d > 0; d >>= 1)
    {
        GroupMemoryBarrierWithGroupSync();
        uint right = (2 * thread + 2) * d - 1;
        if (right < SCAN_THREADS)
        {
            uint left = scanTree[right - d];
            scanTree[right - d] = scanTree[right];
            scanTree[right] += left;
        }
    }
    GroupMemoryBarrierWithGroupSync();
    uint prefix = scanTree[thread];
    GroupMemoryBarrierWithGroupSync();
    return prefix;
}

#endif
