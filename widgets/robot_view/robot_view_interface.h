// The 3D view as the rest of the GUI sees it: draws a core/render scene description. Keeps Qt3D
// (deprecated from Qt 6.8) out of every other file, so the backend can be swapped.
#pragma once

#include <QImage>
#include <functional>

#include "core/render/scene_description.h"

class QWidget;

namespace sb {

class SceneView {
public:
    virtual ~SceneView() = default;

    virtual QWidget* widget() = 0;
    // Draws the description. Drawables keep their id from one call to the next, so a view only
    // moves what moved; paths are rebuilt only when their points change.
    virtual void setScene(const SceneDescription& scene) = 0;
    virtual void setCamera(const Camera& camera) = 0;
    virtual Camera camera() const = 0;
    // Frames the current scene from a preset side.
    virtual void showPreset(CameraPreset preset) = 0;
    // Renders a frame and hands its image over once it is on screen (later, on the GUI thread).
    virtual void captureFrame(std::function<void(const QImage&)> done) = 0;
};

}  // namespace sb
