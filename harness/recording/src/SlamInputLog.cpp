#include "harness/recording/SlamInputLog.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {

namespace {

constexpr char kHeader[] = "slamsim slam inputs 1\n";
// Record tags besides the messages' own (SlamMessage's kLogTag).
constexpr char kStart3d = 'S', kScanTruth = 'T';
// No list in a message of this project comes near this; a larger count is a corrupt file.
constexpr std::uint32_t kMaxItems = 1u << 26;

static_assert(std::numeric_limits<double>::is_iec559, "the log stores IEEE doubles as they are");

template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(T::fields(std::declval<T&>(), std::declval<int&>()))>>
    : std::true_type {};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// The bytes a value of T takes at least (a list or a string: its count only), to check a
// count against what is left of the file before anything is allocated.
struct MinimumSize {
  size_t bytes = 0;
  template <class T>
  void operator()(const T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
      bytes += sizeof(T);
    } else if constexpr (HasFields<T>::value) {
      T::fields(value, *this);
    } else if constexpr (IsVector<T>::value || std::is_same_v<T, std::string>) {
      bytes += sizeof(std::uint32_t);
    } else if constexpr (IsOptional<T>::value) {
      bytes += 1;
    } else if constexpr (std::is_same_v<T, core::Pose2> || std::is_same_v<T, core::Twist2>) {
      bytes += 3 * sizeof(double);
    } else if constexpr (std::is_same_v<T, Eigen::Isometry3d>) {
      bytes += 16 * sizeof(double);
    } else {
      bytes += sizeof(typename T::Scalar) * T::SizeAtCompileTime;  // a fixed Eigen matrix
    }
  }
};

template <class T>
size_t minimumSize() {
  MinimumSize size;
  size(T{});
  return size.bytes;
}

// Writes every field of a value to `file`, as docs/RECORDING.md lays them out; a failed write
// is kept in `failed` for close() to report.
struct FieldWriter {
  std::FILE* file;
  bool& failed;

  void put(const void* data, size_t bytes) {
    if (bytes > 0 && std::fwrite(data, 1, bytes, file) != bytes) failed = true;
  }

  template <class T>
  void operator()(const T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
      put(&value, sizeof value);
    } else if constexpr (HasFields<T>::value) {
      T::fields(value, *this);
    } else if constexpr (IsVector<T>::value) {
      count(value.size());
      if constexpr (std::is_arithmetic_v<typename T::value_type>) {
        put(value.data(), value.size() * sizeof(typename T::value_type));
      } else {
        for (const auto& item : value) (*this)(item);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      count(value.size());
      put(value.data(), value.size());
    } else if constexpr (IsOptional<T>::value) {
      (*this)(static_cast<std::uint8_t>(value ? 1 : 0));
      if (value) (*this)(*value);
    } else if constexpr (std::is_same_v<T, core::Pose2>) {
      for (double v : {value.x, value.y, value.yaw}) (*this)(v);
    } else if constexpr (std::is_same_v<T, core::Twist2>) {
      for (double v : {value.vx, value.vy, value.wz}) (*this)(v);
    } else if constexpr (std::is_same_v<T, Eigen::Isometry3d>) {
      put(value.matrix().data(), 16 * sizeof(double));
    } else {
      put(value.data(), sizeof(typename T::Scalar) * T::SizeAtCompileTime);
    }
  }
  void count(size_t n) { (*this)(static_cast<std::uint32_t>(n)); }
};

// Reads fields off the file's bytes, naming the record that ended early.
class RecordReader {
 public:
  RecordReader(const std::string& path, const std::vector<char>& bytes)
      : path_(path), bytes_(bytes) {}

  bool atEnd() const { return pos_ == bytes_.size(); }
  void begin(std::int64_t index, const char* kind) {
    index_ = index;
    kind_ = kind;
  }

  void get(void* out, size_t n) {
    if (bytes_.size() - pos_ < n) fail("ends early");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  template <class T>
  T get() {
    T v;
    get(&v, sizeof v);
    return v;
  }
  // Reads every field of `value`, the inverse of FieldWriter.
  template <class T>
  void operator()(T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
      get(&value, sizeof value);
    } else if constexpr (HasFields<T>::value) {
      T::fields(value, *this);
    } else if constexpr (IsVector<T>::value) {
      using Item = typename T::value_type;
      value.resize(count(minimumSize<Item>()));
      if constexpr (std::is_arithmetic_v<Item>) {
        get(value.data(), value.size() * sizeof(Item));
      } else {
        for (Item& item : value) (*this)(item);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      value.resize(count(1));
      get(value.data(), value.size());
    } else if constexpr (IsOptional<T>::value) {
      value.reset();
      if (get<std::uint8_t>() != 0) (*this)(value.emplace());
    } else if constexpr (std::is_same_v<T, core::Pose2>) {
      for (double* v : {&value.x, &value.y, &value.yaw}) (*this)(*v);
    } else if constexpr (std::is_same_v<T, core::Twist2>) {
      for (double* v : {&value.vx, &value.vy, &value.wz}) (*this)(*v);
    } else if constexpr (std::is_same_v<T, Eigen::Isometry3d>) {
      get(value.matrix().data(), 16 * sizeof(double));
    } else {
      get(value.data(), sizeof(typename T::Scalar) * T::SizeAtCompileTime);
    }
  }
  std::string headerProblem() {
    const size_t n = sizeof kHeader - 1;
    if (bytes_.size() < n || std::memcmp(bytes_.data(), kHeader, n) != 0) {
      return path_ + ": not a slamsim SLAM input log (no \"slamsim slam inputs 1\" header)";
    }
    pos_ = n;
    return "";
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw core::IoError(path_ + ": record " + std::to_string(index_) + " (" + kind_ + ") " +
                        problem);
  }

 private:
  // A count of items of at least `item_bytes` each, which the rest of the file must be able to
  // hold (checked before anything is allocated for them).
  std::uint32_t count(size_t item_bytes) {
    const auto n = get<std::uint32_t>();
    if (n > kMaxItems) fail("holds an impossible count " + std::to_string(n));
    if (static_cast<std::uint64_t>(n) * item_bytes > bytes_.size() - pos_) fail("ends early");
    return n;
  }

  std::string path_;
  const std::vector<char>& bytes_;
  size_t pos_ = 0;
  std::int64_t index_ = 0;
  const char* kind_ = "";
};

// The truths of `shape`, in the log's order: the 3D one first. `truth` holds every one of them.
template <class Truth, class Visit>
void visitTruth(const TruthShape& shape, Truth& truth, Visit& visit) {
  if (shape.base3d) {
    auto& t = *truth.base3d;
    visit(t.time);
    visit(t.position);
    visit(t.orientation.coeffs());
  }
  if (shape.base2d) visit(*truth.base2d);
}

// Reads a message of the alternative `I` of SlamMessage.
template <size_t I>
core::SlamMessage readMessage(RecordReader& r) {
  std::variant_alternative_t<I, core::SlamMessage> message;
  r(message);
  return message;
}

template <size_t... I>
constexpr auto messageReaders(std::index_sequence<I...>) {
  return std::array<core::SlamMessage (*)(RecordReader&), sizeof...(I)>{&readMessage<I>...};
}
constexpr auto kMessageReaders =
    messageReaders(std::make_index_sequence<core::kMessageKindCount>());

std::vector<char> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::IoError(path + ": cannot read the SLAM input log");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads one record after its tag and hands it to `sink` (null: only counted).
void readRecord(char tag, RecordReader& r, SlamInputSink* sink, SlamInputCounts& counts) {
  if (tag == kStart3d) {
    Eigen::Isometry3d t;
    r(t);
    if (sink) sink->start3d(t);
    return;
  }
  if (tag == kScanTruth) {
    double start = 0.0, end = 0.0;
    core::Pose2 at_start, at_end;
    r(start);
    r(at_start);
    r(end);
    r(at_end);
    if (sink) sink->scanTruth(start, at_start, end, at_end);
    return;
  }
  const std::optional<core::MessageKind> kind = core::messageKindOfLogTag(tag);
  if (!kind) r.fail("has an unknown tag");
  const core::SlamMessage message = kMessageReaders[static_cast<size_t>(*kind)](r);
  const TruthShape shape = truthShapeOf(*kind);
  MessageTruth truth;
  if (shape.base3d) truth.base3d.emplace();
  if (shape.base2d) truth.base2d.emplace();
  visitTruth(shape, truth, r);
  ++counts.messages[static_cast<size_t>(*kind)];
  if (sink) sink->message(message, truth);
}

const char* kindOf(char tag) {
  if (tag == kStart3d) return "start";
  if (tag == kScanTruth) return "scan truth";
  const std::optional<core::MessageKind> kind = core::messageKindOfLogTag(tag);
  return kind ? core::messageKindName(*kind) : "unknown";
}

// Every record of the file's bytes, checked and counted, each handed to `sink` unless null.
SlamInputCounts readLog(const std::string& path, const std::vector<char>& bytes,
                        SlamInputSink* sink) {
  RecordReader r(path, bytes);
  const std::string problem = r.headerProblem();
  if (!problem.empty()) throw core::IoError(problem);
  SlamInputCounts counts;
  for (std::int64_t index = 0; !r.atEnd(); ++index) {
    r.begin(index, "tag");
    const char tag = r.get<char>();
    r.begin(index, kindOf(tag));
    readRecord(tag, r, sink, counts);
  }
  return counts;
}

}  // namespace

SlamInputLogWriter::SlamInputLogWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw core::IoError(path + ": cannot create the SLAM input log");
  FieldWriter{file_, failed_}.put(kHeader, sizeof kHeader - 1);
}

SlamInputLogWriter::~SlamInputLogWriter() {
  if (file_) std::fclose(file_);
}

void SlamInputLogWriter::start3d(const Eigen::Isometry3d& base_at_start) {
  FieldWriter write{file_, failed_};
  write(kStart3d);
  write(base_at_start);
}

void SlamInputLogWriter::scanTruth(double start, const core::Pose2& at_start, double end,
                                   const core::Pose2& at_end) {
  FieldWriter write{file_, failed_};
  write(kScanTruth);
  write(start);
  write(at_start);
  write(end);
  write(at_end);
}

void SlamInputLogWriter::message(const core::SlamMessage& message, const MessageTruth& truth) {
  FieldWriter write{file_, failed_};
  const core::MessageKind kind = core::kindOf(message);
  write(core::logTagOf(kind));
  std::visit(write, message);
  const TruthShape shape = truthShapeOf(kind);
  if ((shape.base3d && !truth.base3d) || (shape.base2d && !truth.base2d)) {
    throw std::logic_error(std::string("a ") + core::messageKindName(kind) +
                           " message without the truth it is scored against");
  }
  visitTruth(shape, truth, write);
}

void SlamInputLogWriter::close() {
  if (!file_) return;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw core::IoError(path_ + ": writing the SLAM input log failed");
}

SlamInputLog SlamInputLog::load(const std::string& path) {
  SlamInputLog log;
  log.path_ = path;
  log.bytes_ = readAll(path);
  log.counts_ = readLog(path, log.bytes_, nullptr);
  return log;
}

void SlamInputLog::replay(SlamInputSink& sink) const { readLog(path_, bytes_, &sink); }

}  // namespace slamsim::harness
