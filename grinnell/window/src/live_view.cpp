// The live view (see live_view.h).
#include <grinnell/window/live_view.h>

#include <optional>

#include <grinnell/protocol/disassembler.h>

namespace grinnell::window {

using protocol::Word;

namespace {

constexpr auto SHOW_INTERVAL = std::chrono::microseconds(16667);  // a sixtieth of a second

}  // namespace

std::unique_ptr<LiveView> LiveView::open(device::Device& device, const WindowOptions& options,
                                         std::ostream& console, std::string& error) {
  const device::VideoFrame frame = device.video();
  std::unique_ptr<Window> window = Window::open(frame.width, frame.height, options, error);
  if (!window) return nullptr;
  std::unique_ptr<LiveView> view(new LiveView(device, std::move(window), console));
  view->m_name = options.title;
  view->m_centre.line = unsigned(device.displayedLines()) / 2;
  view->show();
  console << keyLine() << std::flush;
  return view;
}

LiveView::LiveView(device::Device& device, std::unique_ptr<Window> window, std::ostream& console)
    : m_device(device), m_window(std::move(window)), m_console(console) {
  m_window->setKeyHandler([this](int key, int mods) {
    if (const std::optional<OperatorKey> k = keyForCode(key, mods)) press(*k);
  });
  m_window->setCharHandler([this](unsigned c) {
    if (const std::optional<OperatorKey> k = keyForChar(c)) press(*k);
  });
  m_window->setClickHandler([this](int column, int row) { press(clickAt(column, row)); });
}

void LiveView::setName(const std::string& name, int boxes) {
  m_name = name;
  m_boxes = boxes;
  m_shownBoxes = 0;
  m_done = false;
  m_window->setTitle(title());
}

void LiveView::boxShown() {
  ++m_shownBoxes;
  m_window->setTitle(title());
}

void LiveView::done() {
  m_done = true;
  m_window->setTitle(title());
}

void LiveView::setPaused(bool paused) {
  m_paused = paused;
  m_window->setTitle(title());
}

std::string LiveView::title() const {
  if (m_done) return m_name + " - done";
  if (m_paused) return m_name + " - paused";
  if (m_shownBoxes == 0) return m_name;
  return m_name + " - box " + std::to_string(m_shownBoxes) +
         (m_boxes > 0 ? "/" + std::to_string(m_boxes) : "");
}

void LiveView::press(const OperatorKey& key) {
  if (key.action == OperatorAction::Quit) {
    m_quit = true;
    return;
  }
  if (key.action == OperatorAction::Pause || key.action == OperatorAction::Step) {
    if (m_runKeys) m_runKeys(key.action);
    return;
  }
  if (key.action == OperatorAction::PanRight && key.far && m_runKeys &&
      m_runKeys(OperatorAction::Step))
    return;
  if (key.action == OperatorAction::Help) {
    m_console << keyList() << std::flush;
    return;
  }
  m_keys.push_back(key);
}

bool LiveView::quit() const { return m_quit || m_window->closeRequested(); }

std::uint64_t LiveView::generation() const {
  const device::Counters& c = m_device.counters();
  return c.words + c.readbackWords;
}

// A key's words go between two host words only where they cannot change what the host's next
// word does: the unpacker would take them as data, and any command word ends a pending readback.
void LiveView::runKeys(bool hostReading) {
  while (!m_keys.empty()) {
    const bool unpacking = m_device.unpacker().active();
    if (unpacking || (hostReading && m_device.readbackPending())) {
      if (!m_toldWaiting) {
        m_console << (unpacking ? "key waits: the byte unpacker expects more data words\n"
                                : "key waits: the host has not finished its readback\n")
                  << std::flush;
        m_toldWaiting = true;
      }
      return;
    }
    m_toldWaiting = false;
    const OperatorKey key = m_keys.front();
    m_keys.pop_front();
    runKey(key);
  }
}

// One key, in its turn: its words, the ENTER button, or the snapshot of the video output as the
// words before it left it.
void LiveView::runKey(const OperatorKey& key) {
  if (key.action == OperatorAction::Snapshot) {
    if (!m_snapshot) {
      m_console << "snapshot: this program keeps no snapshots\n" << std::flush;
      return;
    }
    m_device.video(m_frame);
    // The host's words so far (the keys' own words not counted): a replay of the host's first
    // that many words shows the same frame, when no key changed the device before.
    const std::uint64_t hostWords = m_device.counters().words - m_keyWords.size();
    m_console << m_snapshot(m_frame) << ", after " << hostWords << " host words";
    if (m_shownBoxes > 0)
      m_console << " (box " << m_shownBoxes << (m_boxes > 0 ? "/" + std::to_string(m_boxes) : "")
                << ")";
    m_console << "\n" << std::flush;
    return;
  }
  const OperatorWords w = operatorWords(key, m_device, m_centre);
  m_console << w.what;
  if (key.action == OperatorAction::Enter &&
      m_device.config().peripheralBit(device::Peripheral::Cursors) >= 0) {
    m_device.pressEnter();
  }
  if (!w.words.empty()) {
    m_device.execute(w.words);
    m_keyWords.insert(m_keyWords.end(), w.words.begin(), w.words.end());
    m_console << ":";
    for (Word word : w.words) m_console << " " << protocol::disassemble(word);
  }
  m_console << "\n" << std::flush;
}

void LiveView::service(bool hostReading) {
  m_window->pollEvents();
  runKeys(hostReading);
  const auto now = std::chrono::steady_clock::now();
  if (generation() != m_shown && now - m_lastShow >= SHOW_INTERVAL) show();
}

void LiveView::show() {
  m_device.video(m_frame);
  m_window->present(m_frame);
  m_shown = generation();
  m_lastShow = std::chrono::steady_clock::now();
}

void LiveView::waitFor(double seconds, bool hostReading) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    runKeys(hostReading);
    if (generation() != m_shown) show();
    const std::chrono::duration<double> left = until - std::chrono::steady_clock::now();
    if (left.count() <= 0.0 || quit()) return;
    m_window->waitEvents(left.count());
  }
}

}  // namespace grinnell::window
