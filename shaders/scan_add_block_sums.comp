#version 430 core
// Pass "scan-add": adds the scanned total of all earlier blocks to every value of each 1024-value block,
// turning per-block exclusive scans (scan_blocks.comp) into the scan of the whole array.
layout(local_size_x = 256) in;

const uint kThreads = 256u;
const uint kBlock = kThreads * 4u;

layout(std430, binding = 0) buffer Values { uvec2 values[]; };
layout(std430, binding = 1) readonly buffer ScannedBlockSums { uvec2 block_offsets[]; };

uniform uint u_count;  // values in the array

void main()
{
    const uvec2 offset = block_offsets[gl_WorkGroupID.x];
    const uint block_start = gl_WorkGroupID.x * kBlock;
    for (uint k = 0u; k < 4u; ++k) {
        const uint i = block_start + k * kThreads + gl_LocalInvocationID.x;
        if (i < u_count) values[i] += offset;
    }
}
