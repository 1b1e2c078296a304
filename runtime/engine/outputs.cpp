#include "runtime/engine/outputs.h"

#include <filesystem>

#include "frontend/xml/state_xml.h"
#include "frontend/xml/xml_writer.h"
#include "runtime/core/export.h"

namespace csl::runtime {

OutputWriter::OutputWriter(std::string dir, FileWriter& writer, OutputWrites mode)
    : dir_(std::move(dir)), writer_(writer) {
  if (mode == OutputWrites::Background) thread_.emplace(writer);
}

bool OutputWriter::check(std::string& error) const {
  return !thread_ || thread_->check(error);
}

bool OutputWriter::flush(std::string& error) {
  return !thread_ || thread_->flush(error);
}

std::string OutputWriter::path_of(const char* name) const {
  return (std::filesystem::path(dir_) / name).string();
}

bool OutputWriter::put(const char* name, std::string text, Text& last, std::string& error) {
  if (text == *last) return true;
  Text next = std::make_shared<const std::string>(std::move(text));
  if (thread_) {
    thread_->submit(path_of(name), next);
  } else if (WriteResult result = writer_.write_atomic(path_of(name), *next); !result.ok) {
    error = result.error;
    return false;
  }
  last = std::move(next);
  return true;
}

bool OutputWriter::refresh(const CslState& state, double now, OutputChanges changes,
                           std::string& error) {
  if (changes.state) {
    ast::Document controller{controller_document(state)};
    if (!put("controller.xml", frontend::write_xml(controller), controller_, error) ||
        !put("tasks.xml", frontend::write_task_state(task_state(state, now)), tasks_, error) ||
        !put("tokens.xml", frontend::write_token_state(token_state(state)), tokens_, error)) {
      return false;
    }
  }
  if (changes.resources) {
    if (!put("resources.xml", frontend::write_resource_state(state.resources()), resources_,
             error)) {
      return false;
    }
  }
  return true;
}

}  // namespace csl::runtime
