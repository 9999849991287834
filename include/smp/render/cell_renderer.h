#pragma once
// MuJoCo's own renderer (mjv_/mjr_) drawing a CellScene into RGB frames, offscreen, headless:
// the camera on the mating faces, the fixture translucent so the part shows inside the hole,
// the text of the moment overlaid, and an inset plot of the sensed |f| and the true depth so far.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "smp/render/cell_scene.h"
#include "smp/render/ffmpeg_writer.h"
#include "smp/render/offscreen_gl.h"

struct mjrRect_;

namespace smp::render {

enum class CameraView {
  kOverview,  // the fixture, the part and the gripper from the start pose down
  kCloseup,   // the mating faces: the hole's mouth and the part's tip
};

// What the frame says beside the picture.
struct FrameText {
  double t = 0.0;             // s, skill time
  std::string state;          // the skill's state
  Vec3 force = Vec3::Zero();  // N, the sensed (conditioned) force, tool frame
  double depth = 0.0;         // m, true insertion depth
  bool seated = false;        // true: seated
  std::string caption;        // bottom line: the skill and the part
};

class CellRenderer {
 public:
  // Makes the GL context and MuJoCo's render context for frames of format.width x height;
  // duration (s) is the inset plot's time axis.
  // @throw std::runtime_error when there is no headless OpenGL (OffscreenGl).
  CellRenderer(const CellScene& scene, const VideoFormat& format, CameraView view, double duration);
  ~CellRenderer();
  CellRenderer(const CellRenderer&) = delete;
  CellRenderer& operator=(const CellRenderer&) = delete;

  // Draws the scene as posed now, the text, and the inset plot with this frame's values added
  // to those of the frames before; returns width x height x 3 bytes, rows bottom-up.
  const std::vector<std::uint8_t>& draw(const FrameText& text);

  const std::string& gl() const noexcept { return gl_.renderer(); }

 private:
  void draw_inset(const mjrRect_& viewport);
  struct Mujoco;  // mjvScene, mjrContext, mjvOption, mjvCamera
  const CellScene& scene_;
  VideoFormat format_;
  OffscreenGl gl_;
  std::unique_ptr<Mujoco> mj_;
  std::vector<std::uint8_t> rgb_;
  double duration_ = 0.0;                 // s
  std::vector<float> t_, force_, depth_;  // s, N, mm: one per frame drawn
};

}  // namespace smp::render
