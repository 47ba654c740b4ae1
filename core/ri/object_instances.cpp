// Retained geometry: ObjectBegin records the requests of a definition,
// ObjectInstance replays them under the current attributes and transformation.
#include "core/ri/context.h"
#include "core/ri/context_state.h"
#include "core/ri/request_args.h"
#include "core/util/quote.h"

namespace reyes {

void RiContext::record(Request& request, const RequestEntry& entry) {
  ObjectDefinition::Step step{request, nullptr};
  switch (entry.kind) {
    case Kind::Declaration:
    case Kind::Unsupported:
      run(request, entry);  // takes effect now, whatever the object
      return;
    case Kind::ObjectBlock:
      throw RibError(request.loc, request.name,
                     "ObjectBegin inside the object definition begun at " + recording_->loc.toString() + "; ignored");
    case Kind::Block: {
      auto& open = recording_->open;
      bool isBegin = request.name.size() > 5 && request.name.compare(request.name.size() - 5, 5, "Begin") == 0;
      if (isBegin) {
        open.emplace_back(request.name, request.loc);
      } else {
        std::string begin = request.name.substr(0, request.name.size() - 3) + "Begin";
        if (open.empty() || open.back().first != begin)
          throw RibError(request.loc, request.name,
                         "no matching " + begin + " inside the object definition begun at " +
                             recording_->loc.toString() + "; ignored");
        open.pop_back();
      }
      break;
    }
    case Kind::Instance: {
      RequestArgs args(request, declarations_, sink_);
      const FileLoc at = args.nextLoc();
      std::string key = args.handle("an object handle");
      args.expectEnd();
      auto it = objects_.find(key);
      if (it == objects_.end()) args.fail(at, "no object has the handle " + clipped(key));
      step.instance = it->second;
      break;
    }
    case Kind::Geometry:
    case Kind::Attribute:
    case Kind::Transform:
    case Kind::Motion:
      break;
    case Kind::Structure:
    case Kind::Option:
    case Kind::Light:
    case Kind::Other:
      throw RibError(request.loc, request.name, "not allowed inside ObjectBegin/ObjectEnd; ignored");
  }
  recording_->steps.push_back(std::move(step));
}

// ObjectBegin handle   (an integer or a string)
void RiContext::objectBegin(RequestArgs& args) {
  std::string handle = args.handle("an object handle");
  args.expectEnd();
  recording_ = std::make_unique<ObjectRecording>();
  recording_->handle = handle;
  recording_->loc = args.loc();
}

// ObjectEnd
void RiContext::objectEnd(RequestArgs& args) {
  if (!recording_) args.fail("no matching ObjectBegin; ignored");
  std::unique_ptr<ObjectRecording> recorded = std::move(recording_);
  args.expectEnd();
  if (!recorded->open.empty()) {
    const auto& [name, loc] = recorded->open.back();
    throw RibError(loc, name,
                   "not closed before ObjectEnd at " + args.loc().toString() + "; the object " +
                       clipped(recorded->handle) + " is discarded");
  }
  auto definition = std::make_shared<ObjectDefinition>();
  definition->handle = recorded->handle;
  definition->loc = recorded->loc;
  definition->steps = std::move(recorded->steps);
  objects_[recorded->handle] = std::move(definition);
}

// ObjectInstance handle
void RiContext::objectInstance(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string key = args.handle("an object handle");
  args.expectEnd();
  auto it = objects_.find(key);
  if (it == objects_.end()) args.fail(at, "no object has the handle " + clipped(key));
  instantiate(it->second, args.loc());
}

void RiContext::instantiate(const std::shared_ptr<const ObjectDefinition>& object, const FileLoc& loc) {
  if (instancingStopped_) return;
  if (instanceDepth_ >= limits_.maxInstanceDepth)
    throw RibError(loc, "ObjectInstance",
                   "object instances nested deeper than " + std::to_string(limits_.maxInstanceDepth) +
                       " levels; ignored");

  // Whatever the definition does to the state ends with it, even on an exception.
  struct Restore {
    RiContext& c;
    std::shared_ptr<const Attributes> attributes = c.attributes_;
    glm::dmat4 ctm = c.ctm_;
    MovingTransform ctmMotion = c.ctmMotion_;
    size_t blocks = c.blocks_.size();
    std::unique_ptr<MotionBlock> outerMotion = std::move(c.motion_);
    ~Restore() {
      while (c.blocks_.size() > blocks) c.popBlock();
      c.attributes_ = std::move(attributes);
      c.ctm_ = ctm;
      c.ctmMotion_ = std::move(ctmMotion);
      c.motion_ = std::move(outerMotion);
      --c.instanceDepth_;
    }
  } restore{*this};
  ++instanceDepth_;

  for (const ObjectDefinition::Step& step : object->steps) {
    if (instancingStopped_) return;
    if (++instancedRequests_ > limits_.maxInstancedRequests) {
      instancingStopped_ = true;
      // Reported at the outermost ObjectInstance: the one in the scene's own text.
      throw RibError(loc, "ObjectInstance",
                     "object instances replayed more than " + std::to_string(limits_.maxInstancedRequests) +
                         " requests in this world; the remaining instances are ignored");
    }
    try {
      if (step.instance)
        instantiate(step.instance, step.request.loc);
      else {
        // A copy: handling a request may take its arrays, and the
        // definition is replayed by every instance.
        Request request = step.request;
        handle(request);
      }
    } catch (const RibError& e) {
      if (instancingStopped_) {
        if (instanceDepth_ > 1) throw;
        throw RibError(loc, e.diagnostic().request, e.diagnostic().message);
      }
      Diagnostic d = e.diagnostic();
      if (!d.loc.file) d.loc = step.request.loc;
      if (d.request.empty()) d.request = step.request.name;
      d.message += " (in ObjectInstance " + clipped(object->handle) + " at " + loc.toString() + ")";
      sink_.report(std::move(d));
    }
  }
}

}  // namespace reyes
