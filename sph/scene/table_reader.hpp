// SPDX-License-Identifier: BSD-3-Clause
// Reads one TOML table key by key, remembers which keys were read, and refuses the rest: every error
// names the file, line, dotted key and what was expected.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "scene/scene.hpp"

namespace surge {

class TableReader {
public:
    TableReader(const toml::table& table, std::string prefix, std::string file);

    double number(std::string_view key, std::string_view unit);
    double number_or(std::string_view key, std::string_view unit, double fallback);
    std::optional<double> optional_number(std::string_view key, std::string_view unit);
    int integer_or(std::string_view key, int fallback);
    bool boolean_or(std::string_view key, bool fallback);
    std::string text_or(std::string_view key, std::string fallback);
    // One of `allowed`, e.g. "cubic_spline"; scene files use words, never codes.
    std::string word_or(std::string_view key, std::initializer_list<std::string_view> allowed, std::string fallback);
    // An array of exactly n numbers.
    Point point(std::string_view key, int n, std::string_view unit);

    std::optional<TableReader> table(std::string_view key);
    std::vector<TableReader> tables(std::string_view key);  // an array of tables, [[key]]

    bool has(std::string_view key) const { return table_.contains(key); }
    std::string dotted(std::string_view key) const;

    // Refuses every key that was not read.
    void finish() const;

    [[noreturn]] void fail(std::string_view key, const std::string& expected) const;

private:
    const toml::node* find(std::string_view key);
    std::string where(const toml::node* node) const;

    const toml::table& table_;
    std::string prefix_;
    std::string file_;
    std::vector<std::string> read_;
};

// Applies "dotted.key=value" to a parsed document (the value is TOML; a bare word is taken as text).
void apply_override(toml::table& doc, const std::string& assignment);

}  // namespace surge
