#pragma once
// Moving a camera with the mouse, as modelling tools do: orbit around the point looked at,
// dolly towards it, pan across the view. Pure functions of the camera, so that the viewer's
// moves can be tested (and replayed by its scripts).

#include "radiant/scene/camera.h"

namespace radiant::live {

// Turns the eye about the look-at point: `yaw` about the camera's up axis, `pitch` about its
// right axis (radians; positive pitch raises the eye). The distance to the look-at point stays;
// the pitch stops short of the up axis, where the view would flip.
Camera orbit(const Camera& camera, float yaw, float pitch);

// Moves the eye towards the look-at point by `factor` of its distance (0.1: a tenth nearer;
// negative: away); the point stays, and the eye never comes nearer than 1e-4 of the point's
// coordinates (it stays where it is instead).
Camera dolly(const Camera& camera, float factor);

// Slides eye and look-at point together across the view by (right, up) times the distance
// between them.
Camera pan(const Camera& camera, float right, float up);

}  // namespace radiant::live
