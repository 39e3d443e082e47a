// EditorWindow: one loop iteration = poll, jobs, script or queued actions, render when dirty, UI, swap.
#include "editor_window.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>

#include "input_error.h"
#include "window_capture.h"

namespace hairshade {

EditorWindow::EditorWindow(GLFWwindow* window, Editor& editor, ScriptRunner* script)
    : window_(window), editor_(editor), script_(script), keys_(window), imgui_(window), panel_(editor) {
    budget_on_open_ = editor.error_budget() > 0.0f;
    progress_ = [this](const std::string& what, double fraction) { show_progress(what, fraction); };
    glfwSwapInterval(script_ ? 0 : 1);
    update_viewport_rect();
    editor_.frame_hair(); // framed for the viewport's aspect, not the scene file's
}

void EditorWindow::framebuffer_size(int& w, int& h) const {
    glfwGetFramebufferSize(window_, &w, &h);
    w = std::max(w, 1), h = std::max(h, 1);
}

void EditorWindow::update_viewport_rect() {
    int w, h;
    framebuffer_size(w, h);
    int left = requests_.show_panel ? std::min(int(Panel::kWidth), w - 1) : 0;
    editor_.set_viewport({left, 0, w - left, h});
}

void EditorWindow::run_commands() {
    std::vector<PanelCommand> now;
    now.swap(commands_);
    for (PanelCommand& c : now) {
        try {
            c();
        } catch (const RenderCancelled&) {
            editor_.note("cancelled");
        } catch (const std::exception& e) {
            editor_.note(e.what());
        }
    }
}

namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

bool EditorWindow::input_changed() {
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    int buttons = 0;
    for (int b = 0; b < 3; ++b) buttons |= glfwGetMouseButton(window_, b) == GLFW_PRESS ? 1 << b : 0;
    int w, h;
    framebuffer_size(w, h);
    bool changed = keys_.pending() || x != cursor_x_ || y != cursor_y_ || buttons != buttons_ || w != width_ ||
                   h != height_ || glfwWindowShouldClose(window_);
    cursor_x_ = x, cursor_y_ = y, buttons_ = buttons, width_ = w, height_ = h;
    return changed;
}

void EditorWindow::render_viewport(double budget_ms) {
    try {
        editor_.render_viewport(progress_, budget_ms);
    } catch (const RenderCancelled&) {
        editor_.note("render cancelled: back to xu");
        if (editor_.view() == DebugView::Error) editor_.set_view(DebugView::Shaded);
        editor_.set_method(ShadingMethod::Xu);
    } catch (const InputError& e) {
        editor_.note(std::string("the frame failed: ") + e.what());
        if (script_) script_error_ = 2;
    } catch (const std::exception& e) {
        editor_.note(std::string("the frame failed (internal): ") + e.what());
        if (script_) script_error_ = 1;
    }
}

void EditorWindow::show_progress(const std::string& what, double fraction) {
    if (in_progress_frame_) return;
    in_progress_frame_ = true;
    // the renderer is between passes: keep its framebuffers and viewport
    GLint draw_fbo = 0, read_fbo = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glfwPollEvents();
    int w, h;
    framebuffer_size(w, h);
    imgui_.begin_frame();
    draw_viewport_image();
    ImGui::SetNextWindowPos(ImVec2(float(w) * 0.5f, float(h) * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(520.0f, 0.0f));
    ImGui::Begin("Rendering", nullptr,
                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    ImGui::Text("%s: %.0f%% done", what.c_str(), 100.0 * fraction);
    ImGui::ProgressBar(float(fraction));
    if (ImGui::Button("Cancel (Esc)")) cancel_requested_ = true;
    for (const KeyPresses::Press& k : keys_.take())
        if (k.key == GLFW_KEY_ESCAPE) cancel_requested_ = true;
    ImGui::End();
    imgui_.end_frame(w, h);
    glfwSwapBuffers(window_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fbo));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    in_progress_frame_ = false;
    if (cancel_requested_ || glfwWindowShouldClose(window_)) {
        cancel_requested_ = false;
        throw RenderCancelled();
    }
}

void EditorWindow::draw_viewport_image() {
    const ImageTexture& t = editor_.viewport_image();
    if (t.empty()) return;
    const ViewportRect& r = editor_.viewport();
    ImGui::GetBackgroundDrawList()->AddImage((ImTextureID)(intptr_t)t.id(), ImVec2(float(r.x), float(r.y)),
                                             ImVec2(float(r.x + r.width), float(r.y + r.height)));
}

void EditorWindow::draw_status_line() {
    int w, h;
    framebuffer_size(w, h);
    ImGui::SetNextWindowPos(ImVec2(0.0f, float(h) - kStatusHeight));
    ImGui::SetNextWindowSize(ImVec2(float(w), kStatusHeight));
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::TextUnformatted(editor_.status_line().c_str());
    std::vector<Editor::JobLine> jobs = editor_.job_lines();
    if (!jobs.empty()) {
        ImGui::SameLine();
        ImGui::Text("| %s %.0f%%", jobs[0].text.c_str(), 100.0 * jobs[0].fraction);
    } else if (editor_.paint_mode) {
        ImGui::SameLine();
        ImGui::TextUnformatted("| painting");
    }
    ImGui::End();
}

void EditorWindow::draw_brush_circle() {
    if (!editor_.paint_mode) return;
    // at the mouse while it is over the viewport (not the panel), else where the last dab was
    const ImGuiIO& io = ImGui::GetIO();
    ImVec2 at;
    if (!io.WantCaptureMouse && ImGui::IsMousePosValid())
        at = io.MousePos;
    else if (editor_.last_dab())
        at = ImVec2(editor_.last_dab()->x, editor_.last_dab()->y);
    else
        return;
    const Brush& b = editor_.brush;
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    // a dark and a light ring, so that the circle shows on dark and blond hair alike; the inner ring is
    // where the falloff begins
    draw->AddCircle(at, b.radius_px + 1.0f, IM_COL32(0, 0, 0, 200), 64, 1.5f);
    draw->AddCircle(at, b.radius_px, b.erase ? IM_COL32(255, 120, 120, 230) : IM_COL32(255, 255, 255, 230), 64, 1.5f);
    if (b.falloff > 0.0f && b.falloff < 1.0f)
        draw->AddCircle(at, b.radius_px * (1.0f - b.falloff), IM_COL32(255, 255, 255, 110), 48, 1.0f);
}

void EditorWindow::draw_ui() {
    int w, h;
    framebuffer_size(w, h);
    imgui_.begin_frame();
    draw_viewport_image();
    input_.handle(editor_, requests_.show_panel, keys_.take());
    if (requests_.show_panel) panel_.draw(float(h), kStatusHeight, commands_, progress_);
    draw_status_line();
    draw_brush_circle();
    // while the camera or a slider is dragged, frames come at half the viewport scale
    editor_.set_preview(input_.moving_camera() || ImGui::IsAnyItemActive());
    // a live edit becomes one undo step when no widget holds it and no stroke goes on
    if (!ImGui::IsAnyItemActive() && !editor_.stroking()) editor_.commit_edit();
    imgui_.end_frame(w, h);
}

int EditorWindow::run() {
    while (!glfwWindowShouldClose(window_)) {
        auto iteration_start = std::chrono::steady_clock::now();
        // nothing to draw but the UI: sleep until an event (or, while a job runs on its thread, a short while
        // for its progress bar), so that the UI thread leaves the cores to the job
        bool work_now = editor_.needs_render() || !commands_.empty() || input_.dragging() || panel_.budget_running() ||
                        (script_ && !editor_.busy());
        if (work_now)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(editor_.busy() ? (script_ ? 0.02 : 0.1) : 0.25);
        update_viewport_rect();
        editor_.poll_jobs();
        // the scene's render.error_budget, once its lights are in; then its search a probe render an iteration
        if (budget_on_open_ && !editor_.busy()) {
            budget_on_open_ = false;
            panel_.start_budget(editor_.error_budget());
        }
        if (panel_.budget_running()) panel_.step_budget();
        if (script_ && !panel_.budget_running() && !budget_on_open_) {
            try {
                script_->step(editor_, requests_, progress_);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "hairshade: %s\n", e.what());
                return 2;
            }
            if (requests_.window_size) {
                glfwSetWindowSize(window_, requests_.window_size->first, requests_.window_size->second);
                requests_.window_size.reset();
            }
            update_viewport_rect(); // the panel may have been hidden
        }
        run_commands();
        if (std::getenv("HAIRSHADE_EDIT_STEPS") && ms_since(iteration_start) > 5.0)
            std::fprintf(stderr, "events, script and commands: %.1f ms\n", ms_since(iteration_start));
        // while the frame refines, the window is redrawn when the input or the image changed, or every
        // kRedrawMs: a UI frame on a software GL costs about as much as a step, and the steps go on between
        bool draw = !editor_.refining() || input_changed() || editor_.image_uploads() != drawn_uploads_ ||
                    std::chrono::steady_clock::now() - last_draw_ >= std::chrono::milliseconds(kRedrawMs);
        render_viewport(draw ? Editor::kStepBudgetMs / 2 : Editor::kStepBudgetMs);
        draw = draw || editor_.image_uploads() != drawn_uploads_ || !editor_.refining();
        if (!draw) {
            if (work_now) editor_.ui_frame_took(ms_since(iteration_start));
            continue;
        }
        last_draw_ = std::chrono::steady_clock::now();
        drawn_uploads_ = editor_.image_uploads();
        if (script_error_) {
            std::fprintf(stderr, "hairshade: script %zu/%zu: %s\n", script_->done(), script_->total(),
                         editor_.messages().empty() ? "the frame failed" : editor_.messages().back().c_str());
            return script_error_;
        }
        auto draw_start = std::chrono::steady_clock::now();
        draw_ui();
        double draw_ms = ms_since(draw_start);
        if (requests_.window_screenshot) {
            std::string path = *requests_.window_screenshot;
            requests_.window_screenshot.reset();
            int w, h;
            framebuffer_size(w, h);
            try {
                save_window_screenshot(path, w, h);
                editor_.note("window screenshot " + path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
            } catch (const std::exception& e) {
                editor_.note(e.what());
                if (script_) {
                    std::fprintf(stderr, "hairshade: window screenshot: %s\n", e.what());
                    return 2;
                }
            }
        }
        auto swap_start = std::chrono::steady_clock::now();
        glfwSwapBuffers(window_);
        double swap_ms = ms_since(swap_start);
        glFinish();
        auto shown = std::chrono::steady_clock::now();
        if (std::getenv("HAIRSHADE_EDIT_STEPS"))
            std::fprintf(stderr, "drawn: ui %.1f ms, swap %.1f ms, finish %.1f ms, frame %.1f ms\n", draw_ms, swap_ms,
                         ms_since(swap_start) - swap_ms, ms_since(iteration_start));
        // the UI frame's time without the wait for events (a refinement never waits)
        if (work_now) editor_.ui_frame_took(ms_since(iteration_start));
        editor_.frame_shown(shown);
        if (script_ && script_->finished(editor_)) return 0;
    }
    return 0;
}

} // namespace hairshade
