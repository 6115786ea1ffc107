#pragma once
// What the view-script fuzz target does with one input, shared with the unit test that replays the
// kept crashers and seeds (tests/robustness/script_parse_test.cpp). Bad input must end in
// vol::InputError with a short message naming the script and line; a script that parses must hold
// only finite numbers, and must parse again, unchanged, from its commands written back out.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz_checks.h"
#include "script_parse.h"

namespace vol::fuzz {

inline void viewScriptOne(std::string_view text) {
    std::vector<viewer::ScriptCommand> commands;
    try {
        commands = viewer::parseScript(text, "fuzz.script");
    } catch (const InputError& e) {
        const std::string m = e.what();
        require(m.rfind("fuzz.script:", 0) == 0, "a script error that does not start with the script's name: " + m.substr(0, 200));
        require(m.size() < 1024, "a script error message of " + std::to_string(m.size()) + " bytes (echoes are capped)");
        return;
    }
    std::string again;
    int previous = 0;
    for (const viewer::ScriptCommand& c : commands) {
        require(!c.words.empty() && c.numbers.size() == c.words.size(), "a command without words, or numbers not one per word");
        require(c.line > previous, "line numbers not increasing");
        previous = c.line;
        for (std::size_t i = 0; i < c.words.size(); ++i) {
            require(!c.words[i].empty() && c.words[i].find_first_of(" \t\r\n\v\f#") == std::string::npos, "a word with a blank or a #");
            require(i > 0 || std::isnan(c.numbers[0]), "the command word has a number");
            require(std::isnan(c.numbers[i]) || std::isfinite(c.numbers[i]), "an infinite number");
        }
        for (std::size_t i = 0; i < c.words.size(); ++i) again += (i ? " " : "") + c.words[i];
        again += '\n';
    }
    std::vector<viewer::ScriptCommand> back;
    try {
        back = viewer::parseScript(again, "again.script");
    } catch (const InputError& e) {
        throw FuzzInvariantError(std::string("a parsed script written back out does not parse: ") + e.what());
    }
    require(back.size() == commands.size(), "written back out, the script has another number of commands");
    for (std::size_t k = 0; k < back.size(); ++k) {
        require(back[k].words == commands[k].words, "written back out, a command's words changed");
        for (std::size_t i = 0; i < back[k].numbers.size(); ++i)
            require(std::isnan(back[k].numbers[i]) ? std::isnan(commands[k].numbers[i]) : back[k].numbers[i] == commands[k].numbers[i],
                    "written back out, a number changed");
    }
}

}  // namespace vol::fuzz
