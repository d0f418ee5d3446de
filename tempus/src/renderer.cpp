#include "tempus/renderer.h"

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "tempus/shading.h"
#include "tempus/tiling.h"
#include "tempus/transparency.h"

namespace tempus {

bool parseBoxOrder(const std::string& name, BoxOrder& out) {
  for (std::size_t i = 0; i < BOX_ORDER_NAMES.size(); ++i) {
    if (BOX_ORDER_NAMES[i] == name) {
      out = BoxOrder(i);
      return true;
    }
  }
  return false;
}

std::vector<BoxPlace> boxOrder(const Scene& scene, BoxOrder order) {
  const int across = scene.boxesAcross(), down = scene.boxesDown(), b = scene.boxSize;
  std::vector<BoxPlace> rowMajor;
  for (int by = 0; by < down; ++by) {
    for (int bx = 0; bx < across; ++bx) {
      // Partial boxes at the right and bottom edges.
      const PixelRect r{bx * b, by * b, std::min((bx + 1) * b, scene.width),
                        std::min((by + 1) * b, scene.height)};
      rowMajor.push_back({by * across + bx, r});
    }
  }
  std::vector<BoxPlace> out;
  const auto at = [&](int bx, int by) { return rowMajor[std::size_t(by * across + bx)]; };
  switch (order) {
    case BoxOrder::RowMajor:
      return rowMajor;
    case BoxOrder::BottomUp:
      for (int by = down - 1; by >= 0; --by)
        for (int bx = 0; bx < across; ++bx) out.push_back(at(bx, by));
      return out;
    case BoxOrder::Serpentine:
      for (int by = 0; by < down; ++by)
        for (int k = 0; k < across; ++k) out.push_back(at(by % 2 ? across - 1 - k : k, by));
      return out;
    case BoxOrder::ColumnMajor:
      for (int bx = 0; bx < across; ++bx)
        for (int by = 0; by < down; ++by) out.push_back(at(bx, by));
      return out;
    case BoxOrder::CentreOut: {
      out = rowMajor;
      const double cx = 0.5 * scene.width, cy = 0.5 * scene.height;
      const auto dist = [&](const BoxPlace& p) {
        const double x = 0.5 * (p.rect.x0 + p.rect.x1) - cx, y = 0.5 * (p.rect.y0 + p.rect.y1) - cy;
        return x * x + y * y;
      };
      std::stable_sort(out.begin(), out.end(),
                       [&](const BoxPlace& a, const BoxPlace& c) { return dist(a) < dist(c); });
      return out;
    }
  }
  return rowMajor;
}

void renderBox(const Scene& scene, const FrameGeometry& geometry, const PixelRect& rect,
               BufferBox& box, ShadowTrace* trace) {
  box.allocate(rect, int(scene.lights.size()));
  tilePolygons(box, geometry.opaque);            // a. tiling into the modified depth buffer
  resolveCells(box, scene);                      //    P and N per visible cell
  shadowBox(box, scene, geometry, trace);        // b. shadows: the paper's steps (1) to (6)
  shadeBox(box, scene);                          // c. preliminary intensities
  compositeTransparent(box, scene, geometry);    // d. transparent objects, farthest first
}

std::unique_ptr<BufferBox> BoxPool::take() {
  std::lock_guard lock(m_mutex);
  if (m_boxes.empty()) return std::make_unique<BufferBox>();
  std::unique_ptr<BufferBox> box = std::move(m_boxes.back());
  m_boxes.pop_back();
  return box;
}

void BoxPool::give(std::unique_ptr<BufferBox> box) {
  if (!box) return;
  std::lock_guard lock(m_mutex);
  m_boxes.push_back(std::move(box));
}

std::size_t BoxPool::kept() const {
  std::lock_guard lock(m_mutex);
  return m_boxes.size();
}

bool renderFrame(const Scene& scene, const FrameGeometry& geometry, BoxSink& sink,
                 const RenderOptions& options) {
  const std::vector<BoxPlace> order = boxOrder(scene, options.order);
  const int total = int(order.size());
  sink.beginFrame(scene, order);
  const int threads = std::max(1, std::min(options.threads, total));
  BoxPool framePool;
  BoxPool& pool = options.pool ? *options.pool : framePool;
  // The calling thread is one of the `threads` workers (the only one with one thread): it renders
  // boxes too, and delivers each in display order as soon as it is ready, so it sleeps only when
  // the box it must deliver next is still being rendered by another thread and no box is left
  // that it may take. Each thread is
  // woken only when it has something to do: the caller when the box it waits for is done, a helper
  // when a delivery makes room. At most `window` boxes are in flight, so memory stays bounded by
  // the boxes in flight, never a frame. Delivered boxes go back to the pool and are used again.
  const int window = 4 * threads;
  std::vector<std::unique_ptr<BufferBox>> slots(static_cast<std::size_t>(window));
  std::vector<int> ready(static_cast<std::size_t>(window), -1);
  std::mutex mutex;
  std::condition_variable boxDone;   // a helper finished the box the caller waits for
  std::condition_variable roomMade;  // the caller delivered a box: a helper may take another
  int next = 0, delivered = 0;
  bool stopping = false;  // proceed said no: helpers take no further box
  bool callerWaiting = false;
  int helpersWaiting = 0;
  // Takes the next box, renders it with the lock released, and puts it in its slot; returns it.
  const auto renderNext = [&](std::unique_lock<std::mutex>& lock) {
    const int k = next++;
    lock.unlock();
    std::unique_ptr<BufferBox> box = pool.take();
    box->exactRecords = options.exactRecords;
    renderBox(scene, geometry, order[std::size_t(k)].rect, *box);
    lock.lock();
    slots[std::size_t(k % window)] = std::move(box);
    ready[std::size_t(k % window)] = k;
    return k;
  };
  const auto helper = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      while (!stopping && next < total && next >= delivered + window) {
        ++helpersWaiting;
        roomMade.wait(lock);
        --helpersWaiting;
      }
      if (stopping || next >= total) return;
      const int k = renderNext(lock);
      if (callerWaiting && k == delivered) boxDone.notify_one();
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(helper);
  {
    std::unique_lock lock(mutex);
    while (delivered < total) {
      const std::size_t slot = std::size_t(delivered % window);
      if (ready[slot] == delivered) {
        const int k = delivered;
        if (options.proceed) {
          lock.unlock();
          const bool go = options.proceed(k, total);
          lock.lock();
          if (!go) {
            stopping = true;
            roomMade.notify_all();
            break;
          }
        }
        std::unique_ptr<BufferBox> box = std::move(slots[slot]);
        ready[slot] = -1;
        lock.unlock();
        sink.deliver(order[std::size_t(k)], *box);  // e. the finished box to the sink
        if (options.progress) options.progress(k + 1, total);
        pool.give(std::move(box));
        lock.lock();
        delivered = k + 1;
        if (helpersWaiting > 0) roomMade.notify_all();
      } else if (next < total && next < delivered + window) {
        renderNext(lock);
      } else {
        callerWaiting = true;
        boxDone.wait(lock);  // the loop checks again: a wake-up without the box changes nothing
        callerWaiting = false;
      }
    }
  }
  for (std::thread& t : helpers) t.join();
  if (stopping) return false;
  sink.endFrame();
  return true;
}

}  // namespace tempus
