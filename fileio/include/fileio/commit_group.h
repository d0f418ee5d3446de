#pragma once
// The outputs of one run, committed as one: a run that writes an image, its records and its trace
// leaves all three or none.
//
//   fileio::CommitGroup group;
//   group.add(*image);
//   group.add(*records);
//   if (!group.commit(error)) ...   // none of them published
//
// commit() first completes every output (all writes checked, every temporary fsynced and closed);
// a failure there publishes nothing. Then the renames (Method::Replace), each existing target
// first linked to a backup name (where its folder allows hard links); if a rename fails, the
// outputs already renamed are taken back (the previous file restored from its backup, or the new
// one removed). Last, the outputs written in place or through (InPlace, WriteThrough), which
// cannot be taken back once written: a failure there still takes back every rename. When all
// succeeded, the backups are removed.
#include <cstddef>
#include <string>
#include <vector>

#include "fileio/output_file.h"

namespace fileio {

class CommitGroup {
 public:
  // The output stays the caller's; it must outlive commit().
  void add(OutputFile& output);
  // False with `error` (naming the output that failed) when any output could not be committed;
  // then none of the renamed ones is left in place.
  bool commit(std::string& error);
  std::size_t size() const { return m_outputs.size(); }

 private:
  std::vector<OutputFile*> m_outputs;
};

}  // namespace fileio
