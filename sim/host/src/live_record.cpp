// The live session's record: the commands file and the rerunnable scenario.
#include "live_record.hpp"

#include "live_apply.hpp"
#include "summary_json.hpp"

#include <stride/core/parameters.hpp>

#include <tinyxml2.h>

#include <fstream>
#include <stdexcept>

namespace stride::sim::detail {
namespace {

namespace fs = std::filesystem;

std::string exact(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// The value as the XML writes it, every number to the last digit (a rerun sets the same double).
std::string valueText(const live::Command& c) {
  switch (c.value_kind) {
    case live::ValueKind::Real: return exact(c.values[0]);
    case live::ValueKind::Array: {
      std::string s;
      for (int i = 0; i < c.count; ++i) {
        s += i ? " " : "";
        s += exact(c.values[static_cast<std::size_t>(i)]);
      }
      return s;
    }
    default: return core::formatParamValue(commandValue(c));
  }
}

std::string commandJson(const live::Command& c) {
  std::string js = std::string("\"type\": \"") + live::toString(c.kind) + "\"";
  switch (c.kind) {
    case live::CommandKind::Set:
      js += ", \"object\": " + jsonString(c.object.data()) + ", \"parameter\": " + jsonString(c.parameter.data()) +
            ", \"value\": " + jsonString(valueText(c));
      break;
    case live::CommandKind::Active:
      js += ", \"term\": " + jsonString(c.object.data()) + (c.flag ? ", \"on\": true" : ", \"on\": false");
      break;
    case live::CommandKind::Push:
      js += ", \"body\": " + jsonString(c.text.data()) + ", \"impulse\": [" + jsonNumber(c.values[0]) + ", " +
            jsonNumber(c.values[1]) + ", " + jsonNumber(c.values[2]) + "], \"duration\": " + jsonNumber(c.duration);
      break;
    case live::CommandKind::Step: js += ", \"cycles\": " + std::to_string(c.cycles); break;
    case live::CommandKind::Reload: js += ", \"hierarchy\": " + jsonString(c.text.data()); break;
    default: break;
  }
  return js;
}

tinyxml2::XMLElement* child(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* root, const char* name) {
  tinyxml2::XMLElement* e = root->FirstChildElement(name);
  if (!e) e = root->InsertEndChild(doc.NewElement(name))->ToElement();
  return e;
}

/// `e`'s children become one `<include file copy>` per copy (a saved scenario saved again loses the old ones).
void setIncludes(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* e, const std::vector<IncludeCopy>& copies) {
  e->DeleteChildren();
  for (const IncludeCopy& c : copies) {
    tinyxml2::XMLElement* x = e->InsertEndChild(doc.NewElement("include"))->ToElement();
    x->SetAttribute("file", c.file.c_str());
    x->SetAttribute("copy", c.copy.c_str());
  }
}

}  // namespace

LiveRecord::LiveRecord(const fs::path& out) : out_(out) {
  const fs::path path = out / "live_commands.jsonl";
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) throw std::runtime_error("cannot write " + path.string());
  taken_.reserve(1024);
}

void writeCopy(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<IncludeCopy> writeIncludeCopies(const fs::path& out, const std::string& stem,
                                            const std::vector<core::IncludedFile>& included) {
  std::vector<IncludeCopy> copies;
  for (const core::IncludedFile& f : included) {
    const std::string copy = (out / (stem + ".include_" + std::to_string(copies.size() + 1) + ".xml")).string();
    writeCopy(copy, f.text);
    copies.push_back({f.path, copy});
  }
  return copies;
}

void LiveRecord::setStart(const std::string& text, const std::string& as, const std::vector<core::IncludedFile>& included) {
  start_copy_ = (out_ / "hierarchy_0.xml").string();
  start_as_ = as;
  writeCopy(start_copy_, text);
  start_includes_ = writeIncludeCopies(out_, "hierarchy_0", included);
}

void LiveRecord::add(const live::Command& c, long cycle, double t, bool ok, const std::string& message) {
  const std::string line = "{\"cycle\": " + std::to_string(cycle) + ", \"time\": " + exact(t) + ", " + commandJson(c) +
                           (ok ? ", \"ok\": true" : ", \"ok\": false") + ", \"message\": " + jsonString(message) + "}\n";
  std::fputs(line.c_str(), file_.get());
  std::fflush(file_.get());
  const bool replayed = c.kind == live::CommandKind::Set || c.kind == live::CommandKind::Active || c.kind == live::CommandKind::Push;
  if (ok && replayed) taken_.push_back({c, t, {}, 0, {}});
}

void LiveRecord::addReload(long cycle, double t, const std::string& file, const std::string& copy,
                           const std::vector<IncludeCopy>& includes, double ramp) {
  live::Command c;
  c.kind = live::CommandKind::Reload;
  live::copyText(c.text, file.data(), file.size());
  add(c, cycle, t, true, "taken; its text as read: " + copy);
  taken_.push_back({c, t, copy, ramp, includes});
}

std::vector<TimelineEntry> LiveRecord::timeline() const {
  std::vector<TimelineEntry> entries;
  for (const Taken& e : taken_) {
    const live::Command& c = e.command;
    if (c.kind == live::CommandKind::Set) entries.push_back({e.time, c.object.data(), c.parameter.data(), valueText(c), 0});
    if (c.kind == live::CommandKind::Active) entries.push_back({e.time, c.object.data(), "active", c.flag ? "true" : "false", 0});
  }
  return entries;
}

void LiveRecord::saveScenario(const std::string& path, const Scenario& sc, double duration, EngineKind engine, double period,
                              const LiveOptions& options) const {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(sc.file.c_str()) != tinyxml2::XML_SUCCESS)
    throw ScenarioError(sc.file + ": cannot read it again to save the session: " + doc.ErrorStr());
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* controller = child(doc, root, "controller");
  controller->SetAttribute("hierarchy", start_copy_.empty() ? fs::absolute(sc.hierarchy).string().c_str() : start_copy_.c_str());
  if (!start_as_.empty()) controller->SetAttribute("as", start_as_.c_str());
  setIncludes(doc, controller, start_includes_);
  tinyxml2::XMLElement* simulation = child(doc, root, "simulation");
  simulation->SetAttribute("duration", exact(duration).c_str());
  simulation->SetAttribute("engine", toString(engine));
  simulation->SetAttribute("period", exact(period).c_str());
  tinyxml2::XMLElement* timeline = child(doc, root, "timeline");
  tinyxml2::XMLElement* pushes = nullptr;
  timeline->InsertEndChild(doc.NewComment(" the command line's --set, then the live session's commands (stride-sim --save-scenario) "));
  std::vector<Taken> all;
  for (const TimelineEntry& e : options.command_line_sets) {
    live::Command c;
    c.kind = live::CommandKind::Set;
    live::copyText(c.object, e.object.data(), e.object.size());
    live::copyText(c.parameter, e.parameter.data(), e.parameter.size());
    c.value_kind = live::ValueKind::Text;
    live::copyText(c.text, e.value.data(), e.value.size());
    all.push_back({c, e.time, {}, 0, {}});
  }
  for (const Push& p : options.command_line_pushes) {
    live::Command c;
    c.kind = live::CommandKind::Push;
    live::copyText(c.text, p.body.data(), p.body.size());
    c.values = {p.impulse.x(), p.impulse.y(), p.impulse.z()};
    c.duration = p.duration;
    all.push_back({c, p.time, {}, 0, {}});
  }
  all.insert(all.end(), taken_.begin(), taken_.end());
  for (const Taken& e : all) {
    const live::Command& c = e.command;
    tinyxml2::XMLElement* x = nullptr;
    if (c.kind == live::CommandKind::Push) {
      if (!pushes) pushes = child(doc, root, "pushes");
      x = pushes->InsertEndChild(doc.NewElement("push"))->ToElement();
      x->SetAttribute("time", exact(e.time).c_str());
      x->SetAttribute("body", c.text.data());
      x->SetAttribute("impulse", (exact(c.values[0]) + " " + exact(c.values[1]) + " " + exact(c.values[2])).c_str());
      x->SetAttribute("duration", exact(c.duration).c_str());
      continue;
    }
    x = timeline->InsertEndChild(doc.NewElement(c.kind == live::CommandKind::Reload ? "reload" : "set"))->ToElement();
    x->SetAttribute("time", exact(e.time).c_str());
    if (c.kind == live::CommandKind::Reload) {
      x->SetAttribute("hierarchy", e.reload_copy.c_str());
      x->SetAttribute("as", fs::absolute(c.text.data()).string().c_str());
      x->SetAttribute("ramp", exact(e.ramp).c_str());
      setIncludes(doc, x, e.includes);
      continue;
    }
    x->SetAttribute("object", c.object.data());
    x->SetAttribute("parameter", c.kind == live::CommandKind::Active ? "active" : c.parameter.data());
    x->SetAttribute("value", c.kind == live::CommandKind::Active ? (c.flag ? "true" : "false") : valueText(c).c_str());
  }
  if (doc.SaveFile(path.c_str()) != tinyxml2::XML_SUCCESS) throw std::runtime_error("cannot write " + path);
}

}  // namespace stride::sim::detail
