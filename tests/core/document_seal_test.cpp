#include "core/document_seal.hpp"

#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

std::string refusal(const nlohmann::json& doc) {
  try {
    check_document_seal(doc, "m.json");
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(DocumentSeal, ASealedDocumentChecksAndAnyChangedValueDoesNot) {
  nlohmann::json doc = {{"generation", 12}, {"files", {"a", "b"}}, {"rate", 0.25}};
  seal_document(doc);
  EXPECT_EQ(refusal(doc), "");
  // Indentation is not content: the checksum is of the parsed document.
  EXPECT_EQ(refusal(nlohmann::json::parse(doc.dump(4))), "");
  for (const char* edit : {"generation", "files", "rate"}) {
    nlohmann::json changed = doc;
    changed[edit] = 13;
    EXPECT_EQ(refusal(changed),
              "m.json: content_sha256: the content does not match its checksum (the file was "
              "changed after it was written)")
        << edit;
  }
  nlohmann::json unsealed = doc;
  unsealed.erase("content_sha256");
  EXPECT_NE(refusal(unsealed).find("m.json: content_sha256: missing"), std::string::npos);
  // Sealing again gives the same value.
  nlohmann::json again = doc;
  seal_document(again);
  EXPECT_EQ(again, doc);
}

}  // namespace
}  // namespace gnp
