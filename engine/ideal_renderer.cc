#include "engine/ideal_renderer.h"

#include <cmath>

namespace photomodel {
namespace {

// Bilinear RGBA lookup with premultiplied alpha; outside the texture is transparent.
cv::Vec4f SampleTexture(const cv::Mat& t, double tx, double ty) {
  const int x0 = static_cast<int>(std::floor(tx - 0.5)), y0 = static_cast<int>(std::floor(ty - 0.5));
  const double fx = tx - 0.5 - x0, fy = ty - 0.5 - y0;
  cv::Vec4f acc(0, 0, 0, 0);
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int x = x0 + dx, y = y0 + dy;
      if (x < 0 || y < 0 || x >= t.cols || y >= t.rows) continue;
      const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      const cv::Vec4b& p = t.at<cv::Vec4b>(y, x);
      const float a = p[3] / 255.0f;
      acc += cv::Vec4f(p[0] * a, p[1] * a, p[2] * a, a) * static_cast<float>(w);
    }
  }
  return acc;
}

}  // namespace

cv::Point2d PlanarCloth::OriginTexel() const {
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < texture_rgba.rows; ++y)
    for (int x = 0; x < texture_rgba.cols; ++x) {
      const double a = texture_rgba.at<cv::Vec4b>(y, x)[3] > 0 ? 1.0 : 0.0;
      sx += a * (x + 0.5);
      sy += a * (y + 0.5);
      sw += a;
    }
  return sw > 0 ? cv::Point2d(sx / sw, sy / sw) : cv::Point2d(texture_rgba.cols / 2.0, texture_rgba.rows / 2.0);
}

cv::Mat ComputePlaneMap(const PinholeCamera& camera, const RigidTransform& camera_from_plane) {
  cv::Mat map(camera.height, camera.width, CV_32FC2);
  const Eigen::Matrix3d r = camera_from_plane.linear();
  const Eigen::Vector3d t = camera_from_plane.translation();
  const Eigen::Vector3d normal = r.col(2);
  const double plane_offset = normal.dot(t);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray = camera.UnprojectDistorted(Eigen::Vector2d(u, v));
      const double denom = normal.dot(ray);
      cv::Vec2f out(NAN, NAN);
      if (std::abs(denom) > 1e-12) {
        const double s = plane_offset / denom;
        if (s > 0) {
          const Eigen::Vector3d p = r.transpose() * (s * ray - t);
          out = cv::Vec2f(static_cast<float>(p.x()), static_cast<float>(p.y()));
        }
      }
      map.at<cv::Vec2f>(v, u) = out;
    }
  }
  return map;
}

cv::Mat RenderPlanarCloth(const PinholeCamera& camera, const RigidTransform& camera_from_cloth,
                          const PlanarCloth& cloth, const cv::Vec3b& background_rgb, int supersample) {
  cv::Mat image(camera.height, camera.width, CV_8UC3);
  const cv::Point2d origin = cloth.OriginTexel();
  const Eigen::Matrix3d r = camera_from_cloth.linear();
  const Eigen::Vector3d t = camera_from_cloth.translation();
  const Eigen::Vector3d normal = r.col(2);
  const double plane_offset = normal.dot(t);
  const int n = std::max(1, supersample);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      cv::Vec3f color(0, 0, 0);
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const Eigen::Vector2d pixel(u - 0.5 + (sx + 0.5) / n, v - 0.5 + (sy + 0.5) / n);
          const Eigen::Vector3d ray = camera.UnprojectDistorted(pixel);
          const double denom = normal.dot(ray);
          cv::Vec4f sample(0, 0, 0, 0);
          if (std::abs(denom) > 1e-12 && plane_offset / denom > 0) {
            const Eigen::Vector3d p = r.transpose() * ((plane_offset / denom) * ray - t);
            sample = SampleTexture(cloth.texture_rgba, p.x() / cloth.mm_per_texel + origin.x,
                                   p.y() / cloth.mm_per_texel + origin.y);
          }
          const float a = sample[3];
          for (int c = 0; c < 3; ++c) color[c] += sample[c] + (1.0f - a) * background_rgb[c];
        }
      }
      cv::Vec3b& out = image.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c)
        out[c] = cv::saturate_cast<uint8_t>(color[c] / static_cast<float>(n * n));
    }
  }
  return image;
}

}  // namespace photomodel
