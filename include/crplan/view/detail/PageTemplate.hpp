#pragma once
// Filling a page template's markers (src/view/*.html) with text, and making text safe to put there.
#include <string>
#include <string_view>
#include <vector>

namespace crplan::view::detail
{
    struct Fill
    {
        std::string_view marker;
        std::string_view text;
    };

    /// The template with each marker (there once) replaced by its text. The markers are found in the
    /// template, never in filled-in text, which may contain anything.
    std::string assemble(std::string_view page, const std::vector<Fill> &fills);

    /// JSON that can stand inside a <script> element: '<' only occurs in strings there, and as \u003c it
    /// can never close the element.
    std::string scriptSafe(const std::string &json);

    /// What fills a page's @CRPLAN_PAGE_DATA@: a script collecting every script error into the
    /// element #crplan-errors (so that the tests and a user see them), then `json` as the
    /// application/json element #crplan-data.
    std::string pageData(const std::string &json);

    std::string htmlEscaped(const std::string &text);
} // namespace crplan::view::detail
