#ifndef RILL_NEIGHBOUR_LIST_INCLUDED
#define RILL_NEIGHBOUR_LIST_INCLUDED

#include "NeighbourRows.hlsl"

// The neighbours of every sorted slot, listed once per substep by Neighbours/NeighbourList.compute
// after the sort, so that the passes after it (an iterative solve runs dozens) read each particle's
// neighbours instead of searching the rows again. On lavapipe a load whose index differs between
// lanes costs about as much per component as the arithmetic of a pair, and the rows offer three to
// four candidates per neighbour: the list costs about half a load per neighbour instead of ten.
//
// For each of the nine rows (NeighbourRows.hlsl, in the order dz, dy) slot i keeps where the row
// starts in sorted order, as a signed 16-bit offset from i, and a 32-bit mask of which of the row's
// first 32 candidates lie within h (j != i). Walking the rows in order and each mask from its low
// bit visits the neighbours in the order the row search does, so a pass over the list adds the same
// terms in the same order. A mask, unlike a list of offsets, is written once per row: the list is
// built without a store per neighbour, which on lavapipe costs as much as the pass it saves.
//
// Word w of slot i is NeighbourList[w * ParticleCount + i] (the words of neighbouring slots side by
// side, so that the lanes of a GPU read them together): words 0-8 the rows' masks, words 9-13 the
// rows' starts, two per word, low half first, with the slot's state in the high half of word 13. A
// slot with a neighbour past a row's 32nd candidate, or a row starting more than 32,767 slots away,
// is marked LIST_OVERFLOW, and every pass walks the rows for it instead: no neighbour is dropped.

#define LIST_ROWS 9
#define LIST_MASK_WORD 0
#define LIST_START_WORD 9
#define LIST_WORDS 14
#define LIST_STATE_WORD 13
#define LIST_OVERFLOW 1u

// A pass that writes the list (LIST_NEIGHBOURS below) defines NEIGHBOUR_LIST_WRITABLE.
#ifdef NEIGHBOUR_LIST_WRITABLE
RWStructuredBuffer<uint> NeighbourList;
#else
StructuredBuffer<uint> NeighbourList;
#endif
// LIST_WORDS when the list is on, 0 when it is off and every pass walks the rows; set by
// Rill.Sph.Core.NeighbourList.
uint NeighbourListWords;

#define LIST_MASK_BITS 32
#define LIST_MAX_OFFSET 32767

uint ListWord(uint w, uint i)
{
    return NeighbourList[w * ParticleCount + i];
}

// The signed offset in the low half of a word of starts.
int ListedOffset(uint starts)
{
    return asint(starts << 16) >> 16;
}

// The listed neighbours of slot i in row r, which starts at the offset in the low half of starts.
#define LISTED_ROW_(i, r, starts, j, BODY)                                                      \
{                                                                                              \
    uint first_ = (uint)((int)i + ListedOffset(starts));                                       \
    uint mask_ = ListWord(LIST_MASK_WORD + (r), i);                                            \
    while (mask_ != 0)                                                                         \
    {                                                                                          \
        uint j = first_ + firstbitlow(mask_);                                                  \
        mask_ &= mask_ - 1;                                                                    \
        BODY;                                                                                  \
    }                                                                                          \
}

// Runs BODY once for every neighbour j of slot i (j != i, |x_i - x_j| < h), with uint j in scope,
// in the rows' order: from the list, or from the rows where slot i overflowed it. BODY is one
// statement; it sees the same j either way and must not use continue or break.
#define FOR_EACH_NEIGHBOUR(i, xi, j, BODY)                                                      \
{                                                                                              \
    bool listed_ = NeighbourListWords > 0;                                                     \
    if (listed_)                                                                               \
        listed_ = (ListWord(LIST_STATE_WORD, i) >> 16) != LIST_OVERFLOW;                       \
    if (listed_)                                                                               \
    {                                                                                          \
        for (uint r_ = 0; r_ < LIST_ROWS; r_ += 2)                                             \
        {                                                                                      \
            uint starts_ = ListWord(LIST_START_WORD + r_ / 2, i);                              \
            LISTED_ROW_(i, r_, starts_, j, BODY);                                              \
            if (r_ + 1 < LIST_ROWS)                                                            \
                LISTED_ROW_(i, r_ + 1, starts_ >> 16, j, BODY);                                \
        }                                                                                      \
    }                                                                                          \
    else                                                                                       \
    {                                                                                          \
        int3 cell_ = CellOf(xi);                                                               \
        for (int dz_ = -1; dz_ <= 1; dz_++)                                                    \
        for (int dy_ = -1; dy_ <= 1; dy_++)                                                    \
        {                                                                                      \
            uint2 row_ = NeighbourRow(xi, cell_, dy_, dz_);                                    \
            for (uint j = row_.x; j < row_.y; j++)                                             \
            {                                                                                  \
                float3 d_ = xi - SortedPositions[j].xyz;                                       \
                if (j != i && dot(d_, d_) < SmoothingRadius2)                                  \
                    BODY;                                                                      \
            }                                                                                  \
        }                                                                                      \
    }                                                                                          \
}

#ifdef NEIGHBOUR_LIST_WRITABLE

void WriteListWord(uint w, uint i, uint value)
{
    if (NeighbourListWords > 0)
        NeighbourList[w * ParticleCount + i] = value;
}

// Walks the rows for slot i and lists its neighbours, running CANDIDATE (one statement) for every
// candidate j on the way, with float3 d = x_i - x_j in scope: i itself and candidates further than h
// included, so CANDIDATE must add nothing for them by itself. A pass that sums over every candidate
// anyway (a density) lists the neighbours at the cost of a few bit operations per candidate. Nothing
// branches on a candidate: a branch would make the lanes of a batch wait for each other's stores.
#define LIST_NEIGHBOURS(i, xi, j, d, CANDIDATE)                                                 \
{                                                                                              \
    int3 cell_ = CellOf(xi);                                                                   \
    bool fits_ = true;                                                                         \
    uint rowIndex_ = 0;                                                                        \
    uint lowStart_ = 0;                                                                        \
    for (int dz_ = -1; dz_ <= 1; dz_++)                                                        \
    for (int dy_ = -1; dy_ <= 1; dy_++)                                                        \
    {                                                                                          \
        uint2 row_ = NeighbourRow(xi, cell_, dy_, dz_);                                        \
        uint mask_ = 0;                                                                        \
        bool beyond_ = false;                                                                  \
        for (uint j = row_.x; j < row_.y; j++)                                                 \
        {                                                                                      \
            float3 d = xi - SortedPositions[j].xyz;                                            \
            CANDIDATE;                                                                         \
            bool near_ = j != i && dot(d, d) < SmoothingRadius2;                               \
            uint k_ = j - row_.x;                                                              \
            beyond_ = beyond_ || (near_ && k_ >= LIST_MASK_BITS);                              \
            mask_ |= (near_ && k_ < LIST_MASK_BITS ? 1u : 0u) << (k_ & (LIST_MASK_BITS - 1));  \
        }                                                                                      \
        int offset_ = (int)row_.x - (int)i;                                                    \
        fits_ = fits_ && !beyond_ && (mask_ == 0 || abs(offset_) <= LIST_MAX_OFFSET);          \
        uint start_ = mask_ != 0 ? (uint)offset_ & 0xFFFFu : 0u;                               \
        WriteListWord(LIST_MASK_WORD + rowIndex_, i, mask_);                                   \
        if ((rowIndex_ & 1) == 0)                                                              \
            lowStart_ = start_;                                                                \
        else                                                                                   \
            WriteListWord(LIST_START_WORD + rowIndex_ / 2, i, lowStart_ | (start_ << 16));     \
        rowIndex_++;                                                                           \
    }                                                                                          \
    WriteListWord(LIST_STATE_WORD, i, lowStart_ | ((fits_ ? 0u : LIST_OVERFLOW) << 16));       \
}

#endif

#endif
