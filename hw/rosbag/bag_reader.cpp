// Bag 2.0 reader (http://wiki.ros.org/Bags/Format/2.0). The constructor walks the records of the file
// in order — bag header, chunks (whose connection and message data records it parses), index data,
// connections, chunk info — bounding every length by the bytes left, and keeps a message index.
#include "hw/rosbag/bag_reader.hpp"

#include <algorithm>
#include <set>

#include "hw/rosbag/bag_reader_state.hpp"

namespace mwf::rosbag {

BagReader::BagReader(const std::string& path) : state_(std::make_unique<BagReaderState>()) {
  state_->path = path;
  state_->file = std::fopen(path.c_str(), "rb");
  if (state_->file == nullptr) throw BagError(path + ": cannot open bag: " + std::strerror(errno));
  if (fseeko(state_->file, 0, SEEK_END) != 0) throw BagError(path + ": cannot seek: " + std::strerror(errno));
  const off_t size = ftello(state_->file);
  if (size < 0) throw BagError(path + ": cannot tell the file size");
  state_->file_size = static_cast<std::uint64_t>(size);
  state_->Scan();
}

BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

const std::string& BagReader::path() const { return state_->path; }
const std::vector<Connection>& BagReader::connections() const { return state_->connections; }

std::vector<std::string> BagReader::Topics() const {
  std::set<std::string> s;
  for (const Connection& c : state_->connections) s.insert(c.topic);
  return {s.begin(), s.end()};
}

const Connection* BagReader::FindConnection(const std::string& topic) const {
  for (const Connection& c : state_->connections) {
    if (c.topic == topic) return &c;
  }
  return nullptr;
}

std::size_t BagReader::MessageCount(const std::string& topic) const {
  if (topic.empty()) return state_->entries.size();
  std::size_t n = 0;
  for (const internal::Entry& e : state_->entries) n += state_->connections[e.conn].topic == topic ? 1 : 0;
  return n;
}

Time BagReader::StartTime() const { return state_->entries.empty() ? Time{} : state_->entries.front().time; }
Time BagReader::EndTime() const { return state_->entries.empty() ? Time{} : state_->entries.back().time; }

void BagReader::ForEach(const std::function<void(const BagMessage&)>& fn, const std::vector<std::string>& topics) const {
  std::vector<bool> wanted(state_->connections.size(), topics.empty());
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (std::find(topics.begin(), topics.end(), state_->connections[i].topic) != topics.end()) wanted[i] = true;
  }
  BagMessage m;
  for (const internal::Entry& e : state_->entries) {
    if (!wanted[e.conn]) continue;
    const std::vector<std::uint8_t>& chunk = state_->Chunk(e.chunk);
    m.connection = &state_->connections[e.conn];
    m.time = e.time;
    m.data.assign(chunk.begin() + e.offset, chunk.begin() + e.offset + e.length);
    fn(m);
  }
}

std::vector<BagMessage> BagReader::ReadAll(const std::vector<std::string>& topics) const {
  std::vector<BagMessage> out;
  ForEach([&](const BagMessage& m) { out.push_back(m); }, topics);
  return out;
}

}  // namespace mwf::rosbag
