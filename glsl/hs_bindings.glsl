// The binding points of the passes' storage buffers, uniform blocks and samplers: #defines that the shaders
// (layout(binding = ...)) and the C++ that binds them (engine/render/gpu_scene.cpp) both include.
#ifndef HS_BINDINGS_GLSL
#define HS_BINDINGS_GLSL

// storage buffers (std430; layouts mirrored in engine/render/gpu_layout.h)
#define HS_BINDING_POINTS 0
#define HS_BINDING_STRANDS 2
#define HS_BINDING_LIGHTS 3
#define HS_BINDING_DIRECTIONS 4
#define HS_BINDING_POINT_MODIFIERS 5

// uniform blocks (std140; layouts mirrored in engine/render/gpu_layout.h)
#define HS_BINDING_FIBER 0

// texture units of the samplers
#define HS_UNIT_TABLE_C 0
#define HS_UNIT_TABLE_K_TT 1
#define HS_UNIT_TABLE_K_TRT 2
#define HS_UNIT_ENVIRONMENT 3
#define HS_UNIT_LINEAR 4
#define HS_UNIT_VISIBILITY_TANGENT 5
#define HS_UNIT_VISIBILITY_POSITION 6
#define HS_UNIT_DENSITY 7
#define HS_UNIT_TRANSMITTANCE 8
#define HS_UNIT_CONV_TABLE 9
#define HS_UNIT_DUAL_SCATTERING 10
#define HS_UNIT_XU_FIT_TT 12
#define HS_UNIT_XU_FIT_TRT 13
#define HS_UNIT_TABLE_C4 14
#define HS_UNIT_XU_FIT_TT_IMPROVED 11
#define HS_UNIT_TABLE_R_FIT 15
#define HS_UNIT_XU_FIT_TRT_IMPROVED 16

// the visibility target's id channel: a strand index >= 0, else one of these
#define HS_NO_HAIR_ID -1
#define HS_HEAD_ID -2

#endif
