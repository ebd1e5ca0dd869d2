// docs/errors.md is the catalogue of every user-facing error message. This test reads it and, for
// each entry, builds the scenario the entry describes (the bundled scenario with the entry's edits,
// or the entry's own TOML), runs the entry's command line through app::run_cli exactly as the
// executable would, and checks the exit code and that the message appears on stderr. An entry may
// also give further files (a pulse CSV, the partial results of `crashfit merge`), written beside the
// scenario. The format is documented at the top of docs/errors.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "version.h"

namespace crashfit::app {
namespace app_error_catalogue_test {

// Replaces the first occurrence of `from` by `to`; or, with copies > 0, inserts `copies` copies of
// `to` (with {i} replaced by the copy's index) before the first occurrence of `from`.
struct Edit {
  std::string from;
  std::string to;
  int copies = 0;
};

// A further file of an entry, written beside the scenario as `name`.
struct File {
  std::string name;
  std::string text;
  bool has_block = false;
};

struct Entry {
  std::string id;
  int line = 0;  // of the heading in errors.md
  std::string message;
  int exit_code = -1;
  std::string run;
  std::vector<Edit> edits;
  std::string scenario;  // a whole scenario file, instead of edits of the bundled one
  bool has_scenario = false;
  std::vector<File> files;
  bool has_cause = false;
  bool has_fix = false;
};

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The text of an inline code span: `x` or `` x `` (for text that holds a backtick).
std::string code_span(const std::string& s, std::size_t& pos) {
  const std::size_t open = s.find('`', pos);
  if (open == std::string::npos) return {};
  std::size_t ticks = 0;
  while (open + ticks < s.size() && s[open + ticks] == '`') ++ticks;
  const std::string fence(ticks, '`');
  const std::size_t close = s.find(fence, open + ticks);
  if (close == std::string::npos) return {};
  std::string text = s.substr(open + ticks, close - open - ticks);
  if (ticks > 1 && text.size() >= 2 && text.front() == ' ' && text.back() == ' ') text = text.substr(1, text.size() - 2);
  pos = close + ticks;
  return text;
}

// "\n" in an edit is a line break.
std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == 'n') {
      out += '\n';
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<Entry> parse_catalogue(const std::string& text) {
  std::vector<Entry> entries;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool in_toml = false;
  bool in_file = false;
  while (std::getline(in, line)) {
    ++n;
    if (in_toml || in_file) {
      if (line.rfind("  ```", 0) == 0 || line.rfind("```", 0) == 0) {
        in_toml = in_file = false;
      } else {
        std::string& to = in_toml ? entries.back().scenario : entries.back().files.back().text;
        to += (line.rfind("  ", 0) == 0 ? line.substr(2) : line) + "\n";
      }
      continue;
    }
    if (line.rfind("### ", 0) == 0) {
      std::size_t pos = 0;
      Entry e;
      e.id = code_span(line, pos);
      e.line = n;
      entries.push_back(e);
      continue;
    }
    if (entries.empty()) continue;
    Entry& e = entries.back();
    std::size_t pos = 0;
    if (line.rfind("- message: ", 0) == 0) {
      e.message = code_span(line, pos);
    } else if (line.rfind("- exit: ", 0) == 0) {
      e.exit_code = std::stoi(line.substr(8));
    } else if (line.rfind("- run: ", 0) == 0) {
      e.run = code_span(line, pos);
    } else if (line.rfind("- edit: ", 0) == 0) {
      Edit ed;
      ed.from = unescape(code_span(line, pos));
      ed.to = unescape(code_span(line, pos));
      e.edits.push_back(ed);
    } else if (line.rfind("- insert: ", 0) == 0) {
      Edit ed;
      ed.copies = std::stoi(line.substr(10));
      ed.to = unescape(code_span(line, pos));
      ed.from = unescape(code_span(line, pos));
      e.edits.push_back(ed);
    } else if (line.rfind("- delete: ", 0) == 0) {
      e.edits.push_back({unescape(code_span(line, pos)), ""});
    } else if (line.rfind("- scenario:", 0) == 0) {
      e.has_scenario = true;
    } else if (e.has_scenario && e.scenario.empty() && e.files.empty() && line.find("```toml") != std::string::npos) {
      in_toml = true;
    } else if (line.rfind("- file: ", 0) == 0) {
      e.files.push_back({code_span(line, pos), "", false});
    } else if (!e.files.empty() && !e.files.back().has_block &&
               line.find_first_not_of(' ') != std::string::npos &&
               line.compare(line.find_first_not_of(' '), 3, "```") == 0) {
      e.files.back().has_block = true;  // ```csv, ```json or ```text
      in_file = true;
    } else if (line.rfind("- cause: ", 0) == 0) {
      e.has_cause = true;
    } else if (line.rfind("- fix: ", 0) == 0) {
      e.has_fix = true;
    }
  }
  return entries;
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

// Whether `text` from position i matches `message` from position j, where SCENARIO_DIR in the
// message stands for `dir`, SCENARIO for `path` and LINE for a line (or column) number.
bool matches_at(const std::string& text, std::size_t i, const std::string& message, std::size_t j,
                const std::string& path, const std::string& dir) {
  while (j < message.size()) {
    if (message.compare(j, 12, "SCENARIO_DIR") == 0) {
      if (text.compare(i, dir.size(), dir) != 0) return false;
      i += dir.size();
      j += 12;
    } else if (message.compare(j, 8, "SCENARIO") == 0) {
      if (text.compare(i, path.size(), path) != 0) return false;
      i += path.size();
      j += 8;
    } else if (message.compare(j, 4, "LINE") == 0) {
      const std::size_t digits_from = i;
      while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
      if (i == digits_from) return false;
      j += 4;
    } else {
      if (i >= text.size() || text[i] != message[j]) return false;
      ++i;
      ++j;
    }
  }
  return true;
}

bool contains_message(const std::string& text, const std::string& message, const std::string& path,
                      const std::string& dir) {
  for (std::size_t start = 0; start < text.size(); ++start) {
    if (matches_at(text, start, message, 0, path, dir)) return true;
  }
  return false;
}

const std::filesystem::path kSource = CRASHFIT_SOURCE_DIR;

std::vector<Entry> catalogue() {
  const std::string text = read(kSource / "docs" / "errors.md");
  return parse_catalogue(text);
}

TEST(ErrorCatalogue, EveryEntryIsComplete) {
  const std::vector<Entry> entries = catalogue();
  EXPECT_GE(entries.size(), 257u);  // the entries written when this test was last extended: 257
  std::set<std::string> ids;
  for (const Entry& e : entries) {
    SCOPED_TRACE("docs/errors.md:" + std::to_string(e.line) + " " + e.id);
    EXPECT_FALSE(e.id.empty());
    EXPECT_TRUE(ids.insert(e.id).second) << "duplicate id";
    EXPECT_FALSE(e.message.empty()) << "no message";
    // A warning does not stop the run: its entry exits 0; an error exits 1 or 2.
    const bool warning = e.message.rfind("crashfit: warning:", 0) == 0;
    EXPECT_TRUE(warning ? e.exit_code == 0 : (e.exit_code == 1 || e.exit_code == 2))
        << "exit must be 0 for a warning, 1 or 2 for an error";
    EXPECT_TRUE(e.has_cause) << "no cause";
    EXPECT_TRUE(e.has_fix) << "no fix";
    EXPECT_FALSE(e.has_scenario && !e.edits.empty()) << "edits and a scenario of its own";
    std::set<std::string> names;
    for (const File& f : e.files) {
      EXPECT_FALSE(f.name.empty()) << "a file without a name";
      EXPECT_EQ(f.name.find_first_of("/\\"), std::string::npos) << "a file name with a directory: " << f.name;
      EXPECT_NE(f.name, e.id + ".toml") << "a file named as the scenario";
      EXPECT_TRUE(names.insert(f.name).second) << "file given twice: " << f.name;
      EXPECT_TRUE(f.has_block) << "no block for file " << f.name;
    }
  }
}

TEST(ErrorCatalogue, EveryMessageIsProduced) {
  const std::vector<Entry> entries = catalogue();
  const std::string bundled = read(kSource / "scenarios" / "iptm-2018-test3.toml");
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_error_catalogue";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const Entry& e : entries) {
    SCOPED_TRACE("docs/errors.md:" + std::to_string(e.line) + " " + e.id);
    std::string text = e.has_scenario ? e.scenario : bundled;
    for (const Edit& ed : e.edits) {
      const std::size_t at = text.find(ed.from);
      ASSERT_NE(at, std::string::npos) << "edit not found in the scenario: " << ed.from;
      if (ed.copies == 0) {
        text.replace(at, ed.from.size(), ed.to);
        continue;
      }
      std::string copies;
      for (int i = 0; i < ed.copies; ++i) copies += replace_all(ed.to, "{i}", std::to_string(i));
      text.insert(at, copies);
    }
    const std::string path = (dir / (e.id + ".toml")).string();
    std::ofstream(path, std::ios::binary) << text;
    for (const File& f : e.files) {
      std::ofstream(dir / f.name, std::ios::binary) << replace_all(f.text, "@VERSION@", kVersion);
    }
    std::vector<std::string> args = {"crashfit"};
    for (const std::string& w : split_words(e.run)) {
      args.push_back(replace_all(replace_all(w, "SCENARIO_DIR", dir.string()), "SCENARIO", path));
    }
    if (args.size() > 1 && args[1] == "crashfit") args.erase(args.begin() + 1);  // `crashfit ...` as typed
    std::ostringstream out, err;
    const int code = run_cli(args, out, err);
    EXPECT_EQ(code, e.exit_code) << err.str();
    EXPECT_TRUE(contains_message(err.str(), e.message, path, dir.string()))
        << "expected: " << e.message << "\nstderr:   " << err.str();
    for (const File& f : e.files) std::filesystem::remove(dir / f.name);  // no entry sees another's files
  }
  std::filesystem::remove_all(dir);
}

}  // namespace app_error_catalogue_test
}  // namespace crashfit::app
