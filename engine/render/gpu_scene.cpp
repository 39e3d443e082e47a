// GpuScene::bind: the one list of binding points on the C++ side, by the names of glsl/hs_bindings.glsl.
#include "render/gpu_scene.h"

#include "hs_bindings.glsl"

namespace hairshade {

FrameInputs GpuScene::inputs() const {
    FrameInputs in;
    in.light_count = lights.light_count();
    in.direction_count = lights.direction_count();
    in.has_shadowing = shadows.has_shadowing();
    in.shadow_lights = shadows.lights();
    return in;
}

void GpuScene::bind(const FrameTargets& targets) const {
    glBindVertexArray(hair.vertex_array());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_POINTS, hair.points());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_STRANDS, hair.strands());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_POINT_MODIFIERS, hair.point_modifiers());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_LIGHTS, lights.lights());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_DIRECTIONS, lights.directions());
    glBindBufferBase(GL_UNIFORM_BUFFER, HS_BINDING_FIBER, fibre.buffer());
    struct Unit {
        int unit;
        GLenum target;
        GLuint texture;
    };
    const Unit units[] = {{HS_UNIT_TABLE_C, GL_TEXTURE_2D_ARRAY, textures.table_C.get()},
                          {HS_UNIT_TABLE_K_TT, GL_TEXTURE_2D, textures.table_K_TT.get()},
                          {HS_UNIT_TABLE_K_TRT, GL_TEXTURE_2D, textures.table_K_TRT.get()},
                          {HS_UNIT_ENVIRONMENT, GL_TEXTURE_2D, textures.environment.get()},
                          {HS_UNIT_LINEAR, GL_TEXTURE_2D, targets.linear_tex.get()},
                          {HS_UNIT_VISIBILITY_TANGENT, GL_TEXTURE_2D_MULTISAMPLE, targets.vis_tangent.get()},
                          {HS_UNIT_VISIBILITY_POSITION, GL_TEXTURE_2D_MULTISAMPLE, targets.vis_position.get()},
                          {HS_UNIT_DENSITY, GL_TEXTURE_3D, shadows.density.get()},
                          {HS_UNIT_TRANSMITTANCE, GL_TEXTURE_3D, shadows.transmittance.get()},
                          {HS_UNIT_XU_FIT_TT, GL_TEXTURE_2D, fibre.fit_tt()},
                          {HS_UNIT_XU_FIT_TRT, GL_TEXTURE_2D_ARRAY, fibre.fit_trt()},
                          {HS_UNIT_TABLE_C4, GL_TEXTURE_2D_ARRAY, textures.table_C4.get()},
                          {HS_UNIT_XU_FIT_TT_IMPROVED, GL_TEXTURE_2D, fibre.fit_tt_improved()},
                          {HS_UNIT_TABLE_R_FIT, GL_TEXTURE_2D_ARRAY, textures.table_R_fit.get()},
                          {HS_UNIT_XU_FIT_TRT_IMPROVED, GL_TEXTURE_2D_ARRAY, fibre.fit_trt_improved()},
                          {HS_UNIT_DUAL_SCATTERING, GL_TEXTURE_2D_ARRAY, fibre.dual_scattering()},

                          {HS_UNIT_CONV_TABLE, GL_TEXTURE_3D, conv_table.get()}};
    for (const Unit& u : units) {
        glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
        glBindTexture(u.target, u.texture);
    }
}

} // namespace hairshade
