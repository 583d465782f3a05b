#version 430 core
// Pass "scan": exclusive prefix sum of each block of 1024 uvec2 values, in place, and each block's total into
// block_sums[block]. Work-efficient: each invocation sums four values serially, then the group's 256 partial
// sums are scanned with the Blelloch up-sweep / down-sweep in shared memory. Scanning block_sums the same way,
// level by level, and adding the results back (scan_add_block_sums.comp) gives the scan of the whole array.
layout(local_size_x = 256) in;

const uint kThreads = 256u;
const uint kPerThread = 4u;
const uint kBlock = kThreads * kPerThread;

layout(std430, binding = 0) buffer Values { uvec2 values[]; };
layout(std430, binding = 1) writeonly buffer BlockSums { uvec2 block_sums[]; };

uniform uint u_count;  // values in the array

shared uvec2 s_values[kBlock];
shared uvec2 s_partial[kThreads];

void main()
{
    const uint lid = gl_LocalInvocationID.x;
    const uint block_start = gl_WorkGroupID.x * kBlock;
    for (uint k = 0u; k < kPerThread; ++k) {
        const uint i = block_start + k * kThreads + lid;
        s_values[k * kThreads + lid] = i < u_count ? values[i] : uvec2(0u);
    }
    memoryBarrierShared();
    barrier();

    uvec2 running = uvec2(0u);
    for (uint k = 0u; k < kPerThread; ++k) {
        const uvec2 v = s_values[lid * kPerThread + k];
        s_values[lid * kPerThread + k] = running;
        running += v;
    }
    s_partial[lid] = running;
    memoryBarrierShared();
    barrier();

    for (uint stride = 1u; stride < kThreads; stride <<= 1u) {
        const uint i = (lid + 1u) * stride * 2u - 1u;
        if (i < kThreads) s_partial[i] += s_partial[i - stride];
        memoryBarrierShared();
        barrier();
    }
    if (lid == 0u) {
        block_sums[gl_WorkGroupID.x] = s_partial[kThreads - 1u];
        s_partial[kThreads - 1u] = uvec2(0u);
    }
    memoryBarrierShared();
    barrier();
    for (uint stride = kThreads / 2u; stride >= 1u; stride >>= 1u) {
        const uint i = (lid + 1u) * stride * 2u - 1u;
        if (i < kThreads) {
            const uvec2 left = s_partial[i - stride];
            s_partial[i - stride] = s_partial[i];
            s_partial[i] += left;
        }
        memoryBarrierShared();
        barrier();
    }

    const uvec2 prefix = s_partial[lid];
    for (uint k = 0u; k < kPerThread; ++k) s_values[lid * kPerThread + k] += prefix;
    memoryBarrierShared();
    barrier();
    for (uint k = 0u; k < kPerThread; ++k) {
        const uint i = block_start + k * kThreads + lid;
        if (i < u_count) values[i] = s_values[k * kThreads + lid];
    }
}
