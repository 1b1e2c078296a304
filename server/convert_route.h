#pragma once
// POST /api/v1/convert?to=xml|text (docs/SERVER.md, "API"): a controller or a patch, in
// the text syntax or XML, written back in the other (or the same) syntax exactly as
// `cslc to-xml` / `cslc to-text` write it, after the same reading and checking. The
// operator page saves and loads .xml files through it, so the page has no XML writer or
// reader of its own. Nothing of the run is read or changed.
#include <string>
#include <string_view>

#include "frontend/load.h"

namespace csl::server {

struct ConvertAnswer {
  int status = 200;
  std::string body;          // the converted document (200), else the error JSON
  std::string content_type;  // of `body`
};

// `media_type`: the request's Content-Type without parameters, lower case (text/plain,
// text/x-csl: the text syntax; application/xml, text/xml: XML); `to`: "xml" or "text".
// 400 for another `to`, 415 for another type, 422 with located diagnostics when the body
// does not read or check (the lines and columns of the body).
ConvertAnswer convert_document(std::string_view body, std::string_view media_type,
                               std::string_view to, const frontend::ReadOptions& read);

}  // namespace csl::server
