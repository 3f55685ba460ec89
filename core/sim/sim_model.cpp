#include "sim/sim_model.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <utility>

#include "common/error.h"
#include "sim/mujoco_handlers.h"
#include "sim/scara_mjcf.h"

namespace trajlab {

namespace {

// Loads MJCF text through MuJoCo's virtual file system (no file on disk). Returns the model, or
// throws Error with MuJoCo's reason.
mjModel* loadFromMemory(const std::string& mjcf) {
  installMujocoHandlers();
  constexpr const char* kName = "trajlab-scara.xml";
  // mjVFS holds 2000 file names of 1000 bytes: too large for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf.size())) != 0)
    throw Error("MuJoCo could not load the SCARA model: no room in its virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kName)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* model = nullptr;
  try {
    model = mj_loadXML(kName, vfs.get(), error, sizeof error);
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  if (!model) {
    // MuJoCo's messages start with "Error: ", which the prefix says already.
    const std::string reason = error;
    const bool tagged = reason.rfind("Error: ", 0) == 0;
    throw Error("MuJoCo could not load the SCARA model: " + (tagged ? reason.substr(7) : reason));
  }
  return model;
}

// The id of a named element, or throws Error naming what the model lacks.
int idOf(const mjModel* m, int type, const char* kind, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw Error(std::string("the SCARA model has no ") + kind + " named '" + name + "'");
  return id;
}

}  // namespace

SimModel::SimModel(const Scenario& scenario) : SimModel(fromMjcf(scaraMjcf(scenario))) {}

SimModel SimModel::fromMjcf(const std::string& mjcf) {
  mjModel* model = loadFromMemory(mjcf);
  mjData* data = nullptr;
  try {
    data = mj_makeData(model);
  } catch (...) {
    mj_deleteModel(model);
    throw;
  }
  return SimModel(model, data);
}

SimModel::SimModel(mjModel* model, mjData* data) : model_(model), data_(data) {
  try {
    for (int j = 0; j < 2; ++j) {
      const std::string n = std::to_string(j + 1);
      const int joint = idOf(model_, mjOBJ_JOINT, "joint", ("joint" + n).c_str());
      if (model_->jnt_type[joint] != mjJNT_HINGE)
        throw Error("the SCARA model's joint" + n + " is not a hinge");
      qposAddress_[j] = model_->jnt_qposadr[joint];
      dofAddress_[j] = model_->jnt_dofadr[joint];
      actuator_[j] = idOf(model_, mjOBJ_ACTUATOR, "motor", ("motor" + n).c_str());
      linkBody_[j] = idOf(model_, mjOBJ_BODY, "body", ("link" + n).c_str());
    }
    toolSite_ = idOf(model_, mjOBJ_SITE, "site", "tool");
    mj_forward(model_, data_);
  } catch (...) {
    release();
    throw;
  }
}

SimModel::SimModel(SimModel&& other) noexcept
    : model_(std::exchange(other.model_, nullptr)),
      data_(std::exchange(other.data_, nullptr)),
      qposAddress_(other.qposAddress_),
      dofAddress_(other.dofAddress_),
      actuator_(other.actuator_),
      linkBody_(other.linkBody_),
      toolSite_(other.toolSite_) {}

SimModel& SimModel::operator=(SimModel&& other) noexcept {
  if (this != &other) {
    release();
    model_ = std::exchange(other.model_, nullptr);
    data_ = std::exchange(other.data_, nullptr);
    qposAddress_ = other.qposAddress_;
    dofAddress_ = other.dofAddress_;
    actuator_ = other.actuator_;
    linkBody_ = other.linkBody_;
    toolSite_ = other.toolSite_;
  }
  return *this;
}

SimModel::~SimModel() {
  release();
}

void SimModel::release() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
  data_ = nullptr;
  model_ = nullptr;
}

SimModel SimModel::clone() const {
  mjModel* model = mj_copyModel(nullptr, model_);
  mjData* data = nullptr;
  try {
    data = mj_copyData(nullptr, model, data_);
  } catch (...) {
    mj_deleteModel(model);
    throw;
  }
  return SimModel(model, data);
}

void SimModel::setPose(const Joints& q) {
  for (int j = 0; j < 2; ++j) {
    data_->qpos[qposAddress_[j]] = q[j];
    data_->qvel[dofAddress_[j]] = 0;
  }
  mj_forward(model_, data_);
}

Joints SimModel::q() const {
  return {data_->qpos[qposAddress_[0]], data_->qpos[qposAddress_[1]]};
}

Joints SimModel::dq() const {
  return {data_->qvel[dofAddress_[0]], data_->qvel[dofAddress_[1]]};
}

Vec2 SimModel::toolPoint() const {
  const double* p = data_->site_xpos + 3 * toolSite_;
  return {p[0], p[1]};
}

}  // namespace trajlab
