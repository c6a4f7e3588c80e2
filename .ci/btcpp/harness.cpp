// The BehaviorTree.CPP side of the interop check: loads a tree exported by
// `codegen btcpp` with BT::BehaviorTreeFactory, registers a stub for every
// custom node its <TreeNodesModel> declares (actions record the command of
// their resource; evaluations are false, as in `codegen trace`), then ticks
// the tree once per value read from standard input (one per line, the text
// is echoed in the trace), setting the blackboard entry FEATURE to it and
// every other input to NaN. Prints the trace in `codegen trace`'s format:
// `tick,FEATURE,resource,primitive,target`.
//
// usage: harness TREE.xml FEATURE [TRUE_EVALUATIONS] < values
// (TRUE_EVALUATIONS: comma-separated evaluation names that hold; as
// `codegen trace --true`; values may be `NaN`.)

#include <behaviortree_cpp/bt_factory.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// Per resource (by index), the command ticked this tick: "primitive,target".
std::vector<std::string> g_commands;

class PrimitiveStub : public BT::StatefulActionNode
{
public:
  PrimitiveStub(const std::string& name, const BT::NodeConfig& config, std::string id,
                int resource, bool targeted)
    : BT::StatefulActionNode(name, config)
    , id_(std::move(id))
    , resource_(resource)
    , targeted_(targeted)
  {}

  BT::NodeStatus onStart() override
  {
    record();
    return BT::NodeStatus::RUNNING;
  }
  BT::NodeStatus onRunning() override
  {
    record();
    return BT::NodeStatus::RUNNING;
  }
  void onHalted() override {}

private:
  void record()
  {
    if(resource_ < 0)
    {
      return;  // a sensor: drives no resource
    }
    std::string target;
    if(targeted_)
    {
      auto t = getInput<std::string>("target");
      if(!t)
      {
        throw BT::RuntimeError("missing target on ", id_);
      }
      target = t.value();
    }
    auto& slot = g_commands.at(static_cast<size_t>(resource_));
    if(!slot.empty())
    {
      throw BT::RuntimeError("two commands on one resource in one tick: ", slot, " and ",
                             id_);
    }
    slot = id_ + "," + target;
  }

  std::string id_;
  int resource_;
  bool targeted_;
};

class EvaluationStub : public BT::ConditionNode
{
public:
  EvaluationStub(const std::string& name, const BT::NodeConfig& config, bool holds)
    : BT::ConditionNode(name, config), holds_(holds)
  {}
  BT::NodeStatus tick() override
  {
    return holds_ ? BT::NodeStatus::SUCCESS : BT::NodeStatus::FAILURE;
  }

private:
  bool holds_;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> all(const std::string& text, const std::regex& re)
{
  std::vector<std::string> out;
  for(auto it = std::sregex_iterator(text.begin(), text.end(), re);
      it != std::sregex_iterator(); ++it)
  {
    out.push_back((*it)[1].str());
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  if(argc != 3 && argc != 4)
  {
    std::cerr << "usage: harness TREE.xml FEATURE [TRUE_EVALUATIONS] < values\n";
    return 2;
  }
  try
  {
    const std::string xml = slurp(argv[1]);
    const std::string feature = argv[2];
    std::vector<std::string> truths;
    if(argc == 4)
    {
      std::stringstream ts(argv[3]);
      std::string t;
      while(std::getline(ts, t, ','))
      {
        truths.push_back(t);
      }
    }

    const auto resources = all(xml, std::regex("name=\"resource:([^\"]+)\""));
    std::map<std::string, int> resource_index;
    for(size_t i = 0; i < resources.size(); i++)
    {
      resource_index[resources[i]] = static_cast<int>(i);
    }
    std::vector<std::string> inputs;
    std::smatch m;
    if(std::regex_search(xml, m, std::regex("<!-- blackboard inputs:([^(]*)\\(")))
    {
      std::istringstream ss(m[1].str());
      std::string name;
      while(ss >> name)
      {
        inputs.push_back(name);
      }
    }

    const auto models_begin = xml.find("<TreeNodesModel>");
    const auto models_end = xml.find("</TreeNodesModel>");
    if(models_begin == std::string::npos || models_end == std::string::npos)
    {
      throw std::runtime_error("no <TreeNodesModel>");
    }
    const std::string models = xml.substr(models_begin, models_end - models_begin);

    BT::BehaviorTreeFactory factory;
    const std::regex node_re("<(Action|Condition) ID=\"([^\"]+)\">([\\s\\S]*?)</\\1>");
    const std::regex port_re("<input_port name=\"([^\"]+)\"");
    const std::regex res_re("<Metadata resource=\"([^\"]+)\"/>");
    for(auto it = std::sregex_iterator(models.begin(), models.end(), node_re);
        it != std::sregex_iterator(); ++it)
    {
      const std::string kind = (*it)[1].str();
      const std::string id = (*it)[2].str();
      const std::string body = (*it)[3].str();
      BT::TreeNodeManifest manifest;
      manifest.registration_ID = id;
      bool targeted = false;
      for(const auto& port : all(body, port_re))
      {
        manifest.ports.insert(BT::InputPort<std::string>(port));
        targeted |= (port == "target");
      }
      if(kind == "Action")
      {
        manifest.type = BT::NodeType::ACTION;
        int resource = -1;
        std::smatch rm;
        if(std::regex_search(body, rm, res_re))
        {
          auto found = resource_index.find(rm[1].str());
          if(found == resource_index.end())
          {
            throw std::runtime_error("unknown resource " + rm[1].str());
          }
          resource = found->second;
        }
        factory.registerBuilder(
            manifest, [id, resource, targeted](const std::string& name,
                                               const BT::NodeConfig& config) {
              return std::make_unique<PrimitiveStub>(name, config, id, resource, targeted);
            });
      }
      else
      {
        manifest.type = BT::NodeType::CONDITION;
        const bool holds = std::find(truths.begin(), truths.end(), id) != truths.end();
        factory.registerBuilder(
            manifest, [holds](const std::string& name, const BT::NodeConfig& config) {
              return std::make_unique<EvaluationStub>(name, config, holds);
            });
      }
    }

    auto tree = factory.createTreeFromText(xml);
    auto bb = tree.rootBlackboard();
    std::cout << "tick," << feature << ",resource,primitive,target\n";
    std::string line;
    size_t tick = 0;
    while(std::getline(std::cin, line))
    {
      if(line.empty())
      {
        continue;
      }
      const double v = std::strtod(line.c_str(), nullptr);
      for(const auto& name : inputs)
      {
        bb->set<double>(name, name == feature ? v : std::nan(""));
      }
      g_commands.assign(resources.size(), std::string());
      const BT::NodeStatus status = tree.tickOnce();
      if(status != BT::NodeStatus::RUNNING)
      {
        throw std::runtime_error("the tree returned " + BT::toStr(status) +
                                 " instead of RUNNING");
      }
      for(size_t r = 0; r < resources.size(); r++)
      {
        const std::string& c = g_commands[r];
        // A NaN feature is an empty cell, as `codegen trace` writes it.
        std::cout << tick << "," << (std::isnan(v) ? std::string() : line) << ","
                  << resources[r] << "," << (c.empty() ? std::string(",") : c) << "\n";
      }
      tick++;
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "harness: " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
