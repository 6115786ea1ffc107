#include "settings.h"

namespace vol::viewer {

void SettingsHistory::commit() {
    if (edit_ == committed_) return;
    undo_.push_back(committed_);
    if (undo_.size() > 200) undo_.erase(undo_.begin());
    redo_.clear();
    committed_ = edit_;
}

bool SettingsHistory::undo() {
    commit();
    if (undo_.empty()) return false;
    redo_.push_back(edit_);
    edit_ = committed_ = undo_.back();
    undo_.pop_back();
    return true;
}

bool SettingsHistory::redo() {
    commit();
    if (redo_.empty()) return false;
    undo_.push_back(edit_);
    edit_ = committed_ = redo_.back();
    redo_.pop_back();
    return true;
}

void SettingsHistory::restart(const Settings& s) {
    undo_.clear(), redo_.clear();
    edit_ = committed_ = s;
}

}  // namespace vol::viewer
