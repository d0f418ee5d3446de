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
    case BoxOrder::RowMajor: return rowMajor;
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
  tilePolygons(box, geometry.opaque);          // a. tiling into the modified depth buffer
  resolveCells(box, scene);                    //    P and N per visible cell
  shadowBox(box, scene, geometry, trace);      // b. shadows: the paper's steps (1) to (6)
  shadeBox(box, scene);                        // c. preliminary intensities
  compositeTransparent(box, scene, geometry);  // d. transparent objects, farthest first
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

namespace {

// One frame's boxes between the threads that render them and the caller that delivers them, in
// the order they arrive (renderFrame says how the threads share the work).
class FrameSchedule {
 public:
  FrameSchedule(const Scene& scene, const FrameGeometry& geometry, BoxSink& sink,
                const RenderOptions& options, const std::vector<BoxPlace>& order, BoxPool& pool,
                int threads)
      : m_scene(scene),
        m_geometry(geometry),
        m_sink(sink),
        m_options(options),
        m_order(order),
        m_pool(pool),
        m_total(int(order.size())),
        m_window(4 * threads),
        m_slots(std::size_t(m_window)),
        m_ready(std::size_t(m_window), -1) {}

  // A helper thread: renders the next box while there is room, until the frame is done or stopped.
  void help() {
    std::unique_lock lock(m_mutex);
    for (;;) {
      while (!m_stopping && m_next < m_total && m_next >= m_delivered + m_window) {
        ++m_helpersWaiting;
        m_roomMade.wait(lock);
        --m_helpersWaiting;
      }
      if (m_stopping || m_next >= m_total) return;
      const int k = renderNext(lock);
      if (m_callerWaiting && k == m_delivered) m_boxDone.notify_one();
    }
  }

  // The calling thread: delivers every box in order, rendering boxes itself while the next to
  // deliver is not ready; false when `proceed` stopped the frame.
  bool deliverAll() {
    std::unique_lock lock(m_mutex);
    while (m_delivered < m_total) {
      const std::size_t slot = std::size_t(m_delivered % m_window);
      if (m_ready[slot] == m_delivered) {
        if (!deliver(lock, slot)) return false;
      } else if (m_next < m_total && m_next < m_delivered + m_window) {
        renderNext(lock);
      } else {
        m_callerWaiting = true;
        m_boxDone.wait(lock);  // the loop checks again: a wake-up without the box changes nothing
        m_callerWaiting = false;
      }
    }
    return true;
  }

 private:
  // Takes the next box, renders it with the lock released, and puts it in its slot; returns it.
  int renderNext(std::unique_lock<std::mutex>& lock) {
    const int k = m_next++;
    lock.unlock();
    std::unique_ptr<BufferBox> box = m_pool.take();
    box->exactRecords = m_options.exactRecords;
    renderBox(m_scene, m_geometry, m_order[std::size_t(k)].rect, *box);
    lock.lock();
    m_slots[std::size_t(k % m_window)] = std::move(box);
    m_ready[std::size_t(k % m_window)] = k;
    return k;
  }

  // The ready box in `slot` to the sink, unless `proceed` says no (false: the helpers stop).
  bool deliver(std::unique_lock<std::mutex>& lock, std::size_t slot) {
    const int k = m_delivered;
    if (m_options.proceed) {
      lock.unlock();
      const bool go = m_options.proceed(k, m_total);
      lock.lock();
      if (!go) {
        m_stopping = true;
        m_roomMade.notify_all();
        return false;
      }
    }
    std::unique_ptr<BufferBox> box = std::move(m_slots[slot]);
    m_ready[slot] = -1;
    lock.unlock();
    m_sink.deliver(m_order[std::size_t(k)], *box);  // e. the finished box to the sink
    if (m_options.progress) m_options.progress(k + 1, m_total);
    m_pool.give(std::move(box));
    lock.lock();
    m_delivered = k + 1;
    if (m_helpersWaiting > 0) m_roomMade.notify_all();
    return true;
  }

  const Scene& m_scene;
  const FrameGeometry& m_geometry;
  BoxSink& m_sink;
  const RenderOptions& m_options;
  const std::vector<BoxPlace>& m_order;
  BoxPool& m_pool;
  const int m_total, m_window;
  std::vector<std::unique_ptr<BufferBox>> m_slots;
  std::vector<int> m_ready;
  std::mutex m_mutex;
  std::condition_variable m_boxDone;   // a helper finished the box the caller waits for
  std::condition_variable m_roomMade;  // the caller delivered a box: a helper may take another
  int m_next = 0, m_delivered = 0;
  bool m_stopping = false;  // proceed said no: helpers take no further box
  bool m_callerWaiting = false;
  int m_helpersWaiting = 0;
};

}  // namespace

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
  // that it may take. Each thread is woken only when it has something to do: the caller when the
  // box it waits for is done, a helper when a delivery makes room. At most 4 x `threads` boxes
  // are in flight, so memory stays bounded by the boxes in flight, never a frame. Delivered boxes
  // go back to the pool and are used again.
  FrameSchedule schedule(scene, geometry, sink, options, order, pool, threads);
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back([&schedule] { schedule.help(); });
  const bool complete = schedule.deliverAll();
  for (std::thread& t : helpers) t.join();
  if (!complete) return false;
  sink.endFrame();
  return true;
}

}  // namespace tempus
